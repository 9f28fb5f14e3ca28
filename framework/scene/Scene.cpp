#include "framework/scene/Scene.hpp"

#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/base/Types.hpp"
#include "framework/kernels/Kernels.hpp"

namespace pecm {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

double defaultHOverDx(const std::string& method, int dimension) {
  if (dimension < 3) return 1.5;
  for (const char* corrected : {"rkpm", "cspm", "msph", "crksph"}) {
    if (method == corrected) return 1.5;
  }
  return 1.0;
}

Scene Scene::parse(std::shared_ptr<SceneDocument> document) {
  SceneNode root = document->root();
  Scene s{document, root};
  s.plugins = root.strings("plugins");

  const SceneNode run = root.table("run");
  s.tEnd = run.positive("t_end");
  s.method = run.string("method", "sph");
  const long dimension = run.integer("dimension", 1);
  if (dimension < 1 || dimension > 3) {
    run.fail("dimension", "must be 1, 2 or 3 (got " + std::to_string(dimension) + ")");
  }
  s.dimension = static_cast<int>(dimension);
  s.rebalance = run.number("rebalance", 0.0);
  if (s.rebalance != 0.0 && !(s.rebalance >= 1.0)) {
    run.fail("rebalance",
             "must be 0 (never) or >= 1 (the largest rank's work over the mean, "
             "e.g. 1.1)");
  }

  const SceneNode disc = root.table("discretization");
  s.matters = root.tableArray("matter");
  s.modules = root.tableArray("module");
  if (s.matters.empty()) {
    throw InputError(root.location() + ": the scene has no [[matter]] table; add at least one");
  }
  if (disc.has("n_left")) {
    if (disc.has("dx")) disc.fail("n_left", "give either dx or n_left, not both");
    const long n = disc.integer("n_left", 0);
    if (n < 1) disc.fail("n_left", "must be >= 1 (got " + std::to_string(n) + ")");
    // The leftmost matter: the region with the lowest x.
    double lo = kInfinity, hi = 0.0;
    for (const SceneNode& m : s.matters) {
      if (!m.isTable("region")) continue;  // a virtual matter (a beam) has no region
      const auto x = m.table("region").numbers("x");
      if (x.size() == 2 && x[0] < lo) {
        lo = x[0];
        hi = x[1];
      }
    }
    if (!(hi > lo)) disc.fail("n_left", "needs a matter region with x = [low, high]");
    s.dx = (hi - lo) / static_cast<double>(n);
  } else {
    s.dx = disc.positive("dx");
  }
  s.hOverDxDefault = !disc.has("h_over_dx");
  s.hOverDx = disc.positive("h_over_dx", defaultHOverDx(s.method, s.dimension));
  s.maxParticles = disc.integer("max_particles", s.maxParticles);
  if (s.maxParticles < 1) disc.fail("max_particles", "must be >= 1");
  const auto kernels = kernelNames();
  s.kernel = disc.string("kernel", "cubic_spline");
  KernelVariant k;
  if (!makeKernel(s.kernel, k)) {
    std::string list;
    for (const auto& n : kernels) list += (list.empty() ? "" : ", ") + n;
    const std::string near = closestMatch(s.kernel, kernels);
    disc.fail("kernel", "unknown kernel \"" + s.kernel + "\"" +
                            (near.empty() ? "" : "; did you mean \"" + near + "\"?") +
                            " Valid kernels: " + list);
  }

  if (auto integ = root.optionalTable("integrator")) {
    IntegratorSettings& i = s.integrator;
    i.type = integ->choice("type", "arkode_erk", {"arkode_erk", "leapfrog", "leapfrog-bins"});
    i.typeWhere = integ->location("type") + ": " + integ->keyPath("type");
    i.table = integ->string("table", i.table);
    // The name is checked by the time layer (checkButcherTable) when the run is built.
    i.tableWhere = integ->location("table") + ": " + integ->keyPath("table");
    i.cfl = integ->positive("cfl", i.cfl);
    // Its bound (the table's SSP coefficient) is checked by the time layer (checkCfl).
    i.cflWhere = integ->location("cfl") + ": " + integ->keyPath("cfl");
    i.step = integ->choice("step", "cfl", {"cfl", "adaptive"});
    i.rtol = integ->positive("rtol", i.rtol);
    i.atol = integ->positive("atol", i.atol);
    i.maxSteps = integ->integer("max_steps", i.maxSteps);
    if (i.maxSteps <= 0) integ->fail("max_steps", "must be > 0");
  }

  s.outputEvery = s.tEnd / 10.0;
  if (auto out = root.optionalTable("output")) {
    s.outputEvery = out->positive("every", s.outputEvery);
    const double checkpoints = out->positive("checkpoint_every", s.outputEvery);
    const double ratio = checkpoints / s.outputEvery;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1.0) {
      out->fail("checkpoint_every", "must be a whole multiple of output.every (" +
                                        std::to_string(s.outputEvery) + " s)");
    }
    s.checkpointRatio = static_cast<long>(std::round(ratio));
    static const std::vector<std::string> kFields = {"v", "e", "p", "c", "h", "region"};
    for (const std::string& f : out->strings("fields")) {
      if (std::find(kFields.begin(), kFields.end(), f) == kFields.end()) {
        const std::string near = closestMatch(f, kFields);
        std::string list;
        for (const auto& name : kFields) list += (list.empty() ? "" : ", ") + name;
        out->fail("fields",
                  "unknown field \"" + f + "\"" +
                      (near.empty() ? "" : "; did you mean \"" + near + "\"?") +
                      " Valid fields (x, id, matter, m and rho are always written): " + list);
      }
      s.outputFields.push_back(f);
    }
    if (s.checkpointRatio > 1 && !out->has("fields")) {
      out->fail("checkpoint_every",
                "needs output.fields: the snapshots between checkpoints hold x, id and those");
    }
  }

  for (auto& axis : s.boundary) axis = {"buffer", "buffer"};
  s.bufferTime = s.tEnd;
  if (auto b = root.optionalTable("boundary")) {
    for (int a = 0; a < 3; ++a) {
      const auto kinds = b->stringOrStrings(kAxes[a]);
      if (kinds.empty()) continue;
      if (a >= s.dimension)
        b->fail(kAxes[a], "this scene has dimension " + std::to_string(s.dimension));
      if (kinds.size() > 2) b->fail(kAxes[a], "expected one kind or [low, high]");
      s.boundary[a] = {kinds.front(), kinds.back()};
    }
    s.bufferSafety = b->positive("buffer_safety", s.bufferSafety);
    s.bufferTime = b->positive("buffer_time", s.tEnd);
  }

  if (auto g = root.optionalTable("guards")) {
    s.guards.particleOrder = g->boolean("particle_order", s.guards.particleOrder);
    s.guards.orderTolerance = g->positive("order_tolerance", s.guards.orderTolerance, true);
    s.guards.collapse = g->positive("dt_collapse", s.guards.collapse);
    if (s.guards.collapse >= 1.0) {
      g->fail("dt_collapse", "must be in (0, 1): a fraction of the first stable step (got " +
                                 std::to_string(s.guards.collapse) + ")");
    }
  }

  if (auto m = root.optionalTable("metrics")) {
    if (m->has("window")) {
      const auto w = m->numbers("window");
      if (w.size() != 2 || !(w[1] > w[0]))
        m->fail("window", "expected [low, high] with low < high");
      s.metricsWindow = std::array<double, 2>{w[0], w[1]};
    }
    s.metricsRadius = m->positive("radius", 0.0, /*allowZero=*/true);
  }
  return s;
}

std::string Scene::stem() const {
  return document->stem();
}

}  // namespace pecm
