#include "framework/run/Plausibility.hpp"

#include <arkode/arkode_butcher.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/time/ButcherTables.hpp"

namespace pecm {

namespace {

const char* kAxisNames[3] = {"x", "y", "z"};

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// The scene table of a substantial matter, by its name.
const SceneNode* matterNode(const Scene& scene, const SubstantialMatter& m) {
  for (const SceneNode& node : scene.matters) {
    if (node.has("name") && node.string("name") == m.name()) return &node;
  }
  return nullptr;
}

std::string at(const SceneNode& node, const std::string& key) {
  return node.location(key) + ": " + node.keyPath(key);
}

double rhsPerStep(const IntegratorSettings& integrator) {
  if (integrator.type != "arkode_erk") return 1.0;  // leapfrog: one right-hand side per step
  ARKodeButcherTable table = makeButcherTable(integrator.table);
  const double stages = table ? static_cast<double>(table->stages) : 3.0;
  ARKodeButcherTable_Free(table);
  return stages;
}

}  // namespace

double estimatedCostNs(const std::string& method, int dimension) {
  // Whole-process cost per particle and right-hand side, one core, measured on the reference
  // machine (docs/benchmarks.md, "The run-time estimate": ex4 and sod-1d in 1D, make multid's
  // planar Sod and Noh in 2D and 3D), for the SPH family, PECM and the corrected kernels.
  static constexpr double kSph[3] = {160.0, 230.0, 3500.0};
  static constexpr double kPecm[3] = {450.0, 900.0, 15000.0};
  static constexpr double kCorrected[3] = {400.0, 450.0, 7000.0};
  const int d = std::min(std::max(dimension, 1), 3) - 1;
  if (method == "sph" || method == "sph-gradh" || method == "gsph") return kSph[d];
  if (method.rfind("pecm", 0) == 0) return kPecm[d];
  return kCorrected[d];
}

std::string RunEstimate::describe() const {
  std::ostringstream s;
  s.precision(3);
  s << "about " << seconds << " s on one core (" << particles << " particles, about " << steps
    << " steps of " << rhsPerStep << " right-hand sides, " << nanosecondsPerParticleRhs
    << " ns per particle and right-hand side)";
  return s.str();
}

template <int D>
Plausibility checkPlausibility(const Simulation<D>& simulation, const Scene& scene) {
  Plausibility result;
  const ParticleCloud<D>& cloud = simulation.cloud();
  double shortest = kInfinity;
  // On several ranks each holds part of a matter's particles (or none): the same findings on
  // every rank from the largest spacing and the shortest step of all.
  const Communicator& comm = Communicator::world();
  for (const SubstantialMatter* m : simulation.matters()) {
    const SceneNode* node = matterNode(scene, *m);
    const bool here = m->end() > m->begin();
    const double spacing =
        comm.max(here ? cloud.h[static_cast<std::size_t>(m->begin())] / scene.hOverDx : 0.0);
    if (!node || m->startsEmpty() || !(spacing > 0.0)) continue;
    for (int a = 0; a < D; ++a) {
      if (scene.boundary[a][0] == "periodic") continue;  // a slab: its images continue it
      const double across = (m->region().hi[a] - m->region().lo[a]) / spacing;
      if (std::isfinite(across) && across < kFewAcross) {
        result.findings.push_back(
            at(*node, "region") + ": " + number(across) + " particles across " + kAxisNames[a] +
            " at dx = " + number(spacing) + " m, fewer than " + number(kFewAcross) +
            ": the region is a few kernel widths thin and its errors are of that size; dx <= " +
            number((m->region().hi[a] - m->region().lo[a]) / kFewAcross) + " m gives " +
            number(kFewAcross));
      }
    }
    const double rho0 = m->eos().referenceDensity(), rho = m->initialDensity();
    if (std::isfinite(rho0) && rho0 > 0.0 && (rho > 2.0 * rho0 || rho < 0.5 * rho0)) {
      result.findings.push_back(
          at(*node, "rho") + ": the initial density " + number(rho) + " kg/m^3 is " +
          number(rho / rho0) + " times the EOS's reference density rho0 = " + number(rho0) +
          " kg/m^3 (" + m->eos().typeName() + "); SI units are kg/m^3 (1 g/cm^3 = 1000 kg/m^3)");
    }
    const double c = m->eos().soundSpeed(rho, m->initialEnergy());
    if (!std::isfinite(c) || c > 1e5) {
      result.findings.push_back(at(*node, "eos") + ": the initial sound speed is " + number(c) +
                                " m/s" +
                                (std::isfinite(c) ? ", above 1e5 m/s (no matter's is)" : "") +
                                "; check the EOS parameters and the state's units");
    }
    for (Index i = m->begin(); i < m->end(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      double speed = 0.0;
      for (int a = 0; a < D; ++a) speed += cloud.v()[D * k + a] * cloud.v()[D * k + a];
      // The hydro's signal speed (TimeStepLimits.hpp) c + 1.2 (alpha c + beta mu) at alpha = 1,
      // beta = 2, with |mu| ~ |v| (a pair meeting at the particle's speed) and the advection.
      const double signal =
          2.2 * m->eos().soundSpeed(cloud.rho()[k], cloud.e()[k]) + 3.4 * std::sqrt(speed);
      if (signal > 0.0) shortest = std::min(shortest, cloud.h[k] / signal);
    }
  }
  bool buffers = false;
  for (int a = 0; a < D; ++a) {
    buffers |= scene.boundary[a][0] == "buffer" || scene.boundary[a][1] == "buffer";
  }
  if (buffers && scene.bufferTime < scene.tEnd) {
    const auto b = scene.root.optionalTable("boundary");
    result.findings.push_back(
        (b ? at(*b, "buffer_time") : scene.root.location() + ": boundary.buffer_time") +
        ": the buffers are sized for t = " + number(scene.bufferTime) +
        " s, before t_end = " + number(scene.tEnd) +
        " s: waves may reach their outer ends before the end (a run restarted to a later "
        "t_end keeps its particles; size the first run's buffers with boundary.buffer_time)");
  }
  shortest = comm.min(shortest);
  RunEstimate& e = result.estimate;
  e.particles = simulation.particles();
  e.steps = std::isfinite(shortest) ? std::ceil(scene.tEnd / (scene.integrator.cfl * shortest)) : 0;
  e.rhsPerStep = rhsPerStep(scene.integrator);
  e.nanosecondsPerParticleRhs = estimatedCostNs(scene.method, D);
  e.seconds = e.steps * e.rhsPerStep * static_cast<double>(e.particles) *
              e.nanosecondsPerParticleRhs * 1e-9;
  if (e.seconds > kLongRunSeconds) {
    const SceneNode disc = scene.root.table("discretization");
    result.findings.push_back(at(disc, disc.has("n_left") ? "n_left" : "dx") +
                              ": the run would take " + e.describe() +
                              "; a larger dx, a shorter run.t_end or more threads shorten it");
  }
  return result;
}

template Plausibility checkPlausibility<1>(const Simulation<1>&, const Scene&);
template Plausibility checkPlausibility<2>(const Simulation<2>&, const Scene&);
template Plausibility checkPlausibility<3>(const Simulation<3>&, const Scene&);

}  // namespace pecm
