#pragma once
// Test helper: a scene file of the source tree (path relative to it) with --set style overrides,
// parsed, with the built-in catalog; and a run of it that writes no output.
#include <string>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

namespace pecm::test {

struct SourceScene {
  Catalog catalog;
  Scene scene;
  explicit SourceScene(const std::string& file, std::vector<std::string> overrides = {})
      : scene(Scene::parse(
            SceneDocument::load(std::string(PECM_SOURCE_DIR) + "/" + file, overrides))) {
    registerBuiltins(catalog);
  }
};

// Sod's states (rho 1 | 0.125, p 1 | 0.1) on a periodic line of dx = 0.005: two Riemann problems
// whose sums of mass, momentum and energy a conservative method keeps.
inline const char* const kPeriodicSod = R"(
[run]
t_end = 0.05
method = "sph"
[discretization]
dx = 0.005
[boundary]
x = "periodic"
[output]
every = 0.025
[sph]
continuity = "volume"
[[matter]]
name = "left"
class = "fluid"
region = { x = [0.0, 0.5] }
rho = 1.0
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
[[matter]]
name = "right"
class = "fluid"
region = { x = [0.5, 1.0] }
rho = 0.125
p = 0.1
eos = { type = "ideal-gas", gamma = 1.4 }
)";

// A scene given as text ("test.toml" in its messages) with --set style overrides, parsed, with
// the built-in catalog.
struct TextScene {
  Catalog catalog;
  Scene scene;
  explicit TextScene(const std::string& text, std::vector<std::string> overrides = {})
      : scene(Scene::parse(SceneDocument::fromString(text, "test.toml", overrides))) {
    registerBuiltins(catalog);
  }
};

template <int D>
RunSummary runWithoutOutput(Simulation<D>& simulation) {
  RunOptions options;
  options.writeOutput = false;
  return simulation.run(options);
}

// The message of the InputError that building the 1D scene raises, or "no error".
inline std::string inputError(const std::string& file, std::vector<std::string> overrides) {
  try {
    SourceScene s(file, std::move(overrides));
    Simulation<1> simulation(s.scene, s.catalog);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

inline RunSummary runWithoutOutput(const std::string& file, std::vector<std::string> overrides) {
  SourceScene s(file, std::move(overrides));
  Simulation<1> simulation(s.scene, s.catalog);
  return runWithoutOutput(simulation);
}

// A stage over the 1D cloud's positions, velocities and densities with the energies e (the
// state checks' input, checkPhysicalState).
inline StageContext<1> stateStage(const Simulation<1>& sim, double* e) {
  const auto& cloud = sim.cloud();
  StageContext<1> stage;
  stage.n = cloud.size();
  stage.x = cloud.x();
  stage.v = cloud.v();
  stage.rho = cloud.rho();
  stage.e = e;
  return stage;
}

// mean_rho of a method on scenes/bench/sod-1d.toml at n_left, with the settings the bench
// gives the grad-h members (h_over_dx 1.0, cfl 1.0).
inline double sodMeanRho(const std::string& method, int nLeft) {
  return runWithoutOutput(
             "scenes/bench/sod-1d.toml",
             {"run.method=\"" + method + "\"", "discretization.n_left=" + std::to_string(nLeft),
              "discretization.h_over_dx=1.0", "integrator.cfl=1.0"})
      .report.errors.meanAbsRho;
}

}  // namespace pecm::test
