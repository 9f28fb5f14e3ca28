#include "framework/scene/Scene.hpp"

#include "framework/core/Errors.hpp"
#include "framework/kernels/Kernels.hpp"
#include "framework/time/ButcherTables.hpp"

namespace pecm {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

Scene Scene::parse(std::shared_ptr<SceneDocument> document) {
  SceneNode root = document->root();
  Scene s{document, root};
  s.plugins = root.strings("plugins");

  const SceneNode run = root.table("run");
  s.tEnd = run.positive("t_end");
  s.method = run.string("method", "sph");
  s.dimension = static_cast<int>(run.integer("dimension", 1));
  if (s.dimension < 1 || s.dimension > 3) {
    run.fail("dimension", "must be 1, 2 or 3 (got " + std::to_string(s.dimension) + ")");
  }

  const SceneNode disc = root.table("discretization");
  s.dx = disc.positive("dx");
  s.hOverDx = disc.positive("h_over_dx", 1.5);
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
    i.type = integ->choice("type", "arkode_erk", {"arkode_erk"});
    i.table = integ->string("table", i.table);
    if (ARKodeButcherTable t = makeButcherTable(i.table)) {
      ARKodeButcherTable_Free(t);
    } else {
      std::string list;
      for (const auto& n : butcherTableNames()) list += (list.empty() ? "" : ", ") + n;
      integ->fail("table", "unknown Butcher table '" + i.table + "'. Valid tables: " + list);
    }
    i.cfl = integ->positive("cfl", i.cfl);
    if (i.cfl > 1.0) integ->fail("cfl", "must be in (0, 1] (got " + std::to_string(i.cfl) + ")");
    i.step = integ->choice("step", "cfl", {"cfl", "adaptive"});
    i.rtol = integ->positive("rtol", i.rtol);
    i.atol = integ->positive("atol", i.atol);
    i.maxSteps = integ->integer("max_steps", i.maxSteps);
    if (i.maxSteps <= 0) integ->fail("max_steps", "must be > 0");
  }

  s.outputEvery = s.tEnd / 10.0;
  if (auto out = root.optionalTable("output")) {
    s.outputEvery = out->positive("every", s.outputEvery);
  }

  for (auto& axis : s.boundary) axis = {"buffer", "buffer"};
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
  }

  s.matters = root.tableArray("matter");
  if (s.matters.empty()) {
    throw InputError(root.location() + ": the scene has no [[matter]] table; add at least one");
  }
  return s;
}

std::string Scene::stem() const {
  return document->file().stem().string();
}

}  // namespace pecm
