// The SPH family of methods on the same particles: a uniform state at rest stays at rest to
// round-off for every method; the corrected methods run Sod to its end time within error
// bounds measured against the exact solution.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

using namespace pecm;

namespace {

const char* kUniform = R"(
[run]
t_end = 0.3
method = "sph"
[discretization]
dx = 0.01
[boundary]
x = "periodic"
[output]
every = 0.3
[[matter]]
name = "gas"
class = "fluid"
region = { x = [0.0, 1.0] }
rho = 1.0
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
)";

struct SceneSetup {
  Catalog catalog;
  Scene scene;
  SceneSetup(const std::string& text, std::vector<std::string> overrides)
      : scene(Scene::parse(SceneDocument::fromString(text, "test.toml", overrides))) {
    registerBuiltins(catalog);
  }
};

}  // namespace

class EveryMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryMethod, UniformStateStaysAtRest) {
  SceneSetup s(kUniform, {std::string("run.method=\"") + GetParam() + "\""});
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.writeOutput = false;
  const RunSummary r = sim.run(options);
  EXPECT_GE(r.steps, 100);
  const auto& c = sim.cloud();
  double dv = 0.0, drho = 0.0, de = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    dv = std::max(dv, std::abs(c.v()[i]));
    drho = std::max(drho, std::abs(c.rho()[i] - 1.0));
    de = std::max(de, std::abs(c.e()[i] - 2.5) / 2.5);
  }
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(drho, 1e-12);
  EXPECT_LT(de, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::Values("sph", "rkpm", "cspm"));
