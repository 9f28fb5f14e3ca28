// The example plugin (a stiffened-gas EOS in a shared library) loads from a scene's plugins
// list, registers under its file, runs a few steps, and has a consistent sound speed.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

using namespace pecm;

namespace {

const char* kWater = R"(
plugins = ["pecm_stiffened_gas"]
[run]
t_end = 2.0e-6
[discretization]
dx = 0.01
[[matter]]
name = "water"
class = "fluid"
region = { x = [0.0, 0.5] }
rho = 1000.0
p = 1.0e9
eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
[[matter]]
name = "air"
class = "fluid"
region = { x = [0.5, 1.0] }
rho = 1000.0
p = 1.0e5
eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
)";

}  // namespace

TEST(Plugins, StiffenedGasLoadsAndRuns) {
  Catalog catalog;
  registerBuiltins(catalog);
  Scene scene = Scene::parse(SceneDocument::fromString(kWater, "water.toml"));
  EXPECT_FALSE(catalog.eos().contains("stiffened-gas"));
  for (const auto& p : scene.plugins) catalog.loadPlugin(p, ".", "plugins");
  ASSERT_TRUE(catalog.eos().contains("stiffened-gas"));
  ASSERT_EQ(catalog.plugins().size(), 1u);
  EXPECT_NE(catalog.plugins()[0].file.string().find("libpecm_stiffened_gas.so"), std::string::npos);
  EXPECT_EQ(catalog.eos().at("stiffened-gas", "").origin, catalog.plugins()[0].file.string());

  Simulation<1> sim(scene, catalog);
  const Eos& eos = sim.matters()[0]->eos();
  EXPECT_EQ(eos.typeName(), "stiffened-gas");
  // c^2 = dp/drho|_e + p/rho^2 dp/de|_rho by finite differences.
  const double rho = 1100.0, e = 9.0e5, d = 1e-4;
  const double dpdr =
      (eos.pressure(rho * (1 + d), e) - eos.pressure(rho * (1 - d), e)) / (2 * d * rho);
  const double dpde =
      (eos.pressure(rho, e * (1 + d)) - eos.pressure(rho, e * (1 - d))) / (2 * d * e);
  const double c = eos.soundSpeed(rho, e);
  EXPECT_NEAR(c * c, dpdr + eos.pressure(rho, e) / (rho * rho) * dpde, 1e-6 * c * c);
  EXPECT_NEAR(eos.pressure(1000.0, sim.matters()[0]->initialEnergy()), 1.0e9, 1e-3);

  RunOptions options;
  options.writeOutput = false;
  const RunSummary r = sim.run(options);
  EXPECT_GT(r.steps, 3);
  EXPECT_EQ(r.final.mass, r.initial.mass);
}

TEST(Plugins, MissingOrWrongPluginIsBadInput) {
  Catalog catalog;
  registerBuiltins(catalog);
  EXPECT_THROW(catalog.loadPlugin("no_such_plugin", ".", "plugins"), InputError);
  EXPECT_THROW(catalog.loadPlugin("libpecm_physics.so", ".", "plugins"), InputError);
  // Loading the same plugin twice is harmless; registering a name twice is not.
  catalog.loadPlugin("pecm_stiffened_gas", ".", "plugins");
  catalog.loadPlugin("pecm_stiffened_gas", ".", "plugins");
  EXPECT_EQ(catalog.plugins().size(), 1u);
  EXPECT_THROW(catalog.addEos("ideal-gas", "again", nullptr), std::logic_error);
}

namespace {

// A uniform gas column, periodic, falling under the body-force plugin: the pressure forces
// cancel, so every particle's velocity is g t, and the work the force does is the kinetic
// energy gained (the external-energy account).
const char* kFall = R"(
plugins = ["pecm_body_force"]
[run]
t_end = 0.01
[discretization]
dx = 0.01
[boundary]
x = "periodic"
[[matter]]
name = "air"
class = "fluid"
region = { x = [0.0, 1.0] }
rho = 1.2
p = 1.0e5
eos = { type = "ideal-gas", gamma = 1.4 }
[[module]]
type = "body-force"
acceleration = [-9.81]
)";

}  // namespace

TEST(Plugins, BodyForceModuleLoadsAndDoesItsWork) {
  Catalog catalog;
  registerBuiltins(catalog);
  Scene scene = Scene::parse(SceneDocument::fromString(kFall, "fall.toml"));
  EXPECT_FALSE(catalog.modules().contains("body-force"));
  for (const auto& p : scene.plugins) catalog.loadPlugin(p, ".", "plugins");
  ASSERT_TRUE(catalog.modules().contains("body-force"));
  Simulation<1> sim(scene, catalog);
  RunOptions options;
  options.writeOutput = false;
  const RunSummary r = sim.run(options);
  ASSERT_NEAR(r.endTime, 0.01, 1e-15);
  const auto& c = sim.cloud();
  // The pressure forces cancel to round-off (p = 1e5 Pa against rho = 1.2): 6e-13 m/s.
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c.v()[i], -9.81 * 0.01, 1e-11) << i;
  const double mass = r.final.mass;
  // The kinetic energy gained, m (g t)^2 / 2, is the account's work; E - E_external is kept.
  EXPECT_NEAR(r.final.external / (0.5 * mass * std::pow(9.81 * 0.01, 2)), 1.0, 1e-10);
  EXPECT_LT(std::abs(r.report.dERel), 1e-13);
  // Its key is checked like every scene key.
  Scene bad = Scene::parse(SceneDocument::fromString(
      std::string(kFall).replace(std::string(kFall).find("[-9.81]"), 7, "[-9.81, 0.0]"),
      "fall.toml"));
  try {
    Simulation<1> wrong(bad, catalog);
    ADD_FAILURE() << "two components in 1D were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("module.0.acceleration: expected 1 component"),
              std::string::npos)
        << e.what();
  }
}
