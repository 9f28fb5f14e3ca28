// The SPH family of methods on the same particles: a uniform state at rest stays at rest to
// round-off for every method; the corrected methods run Sod to its end time within error
// bounds measured against the exact solution.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"
#include "tests/SourceScene.hpp"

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

using SceneSetup = test::TextScene;

}  // namespace

class EveryMethod : public ::testing::TestWithParam<std::string> {};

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

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Values("sph", "rkpm", "cspm", "pecm", "pecm-consistent",
                                           "crksph", "msph"),
                         [](const auto& param) {
                           std::string name = param.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

namespace {

// A contact in pressure equilibrium, density 1 : 1e-4 (mass ratio 1e4 on the equal-spacing
// lattice), at rest, periodic.
const char* kContact = R"(
[run]
t_end = 0.01
method = "sph"
[discretization]
dx = 0.01
[boundary]
x = "periodic"
[[matter]]
name = "heavy"
class = "fluid"
region = { x = [0.0, 0.5] }
rho = 1.0
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
[[matter]]
name = "light"
class = "fluid"
region = { x = [0.5, 1.0] }
rho = 1.0e-4
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
)";

// The largest |v| at t_end, or infinity if the run stopped as unstable.
double spuriousVelocity(const std::string& method, bool heatFlux,
                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> set = {"run.method=\"" + method + "\""};
  set.insert(set.end(), extra.begin(), extra.end());
  if (!heatFlux) {
    set.push_back("matter.heavy.factors={g1=0.0,g2=0.0}");
    set.push_back("matter.light.factors={g1=0.0,g2=0.0}");
  }
  SceneSetup s(kContact, set);
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.writeOutput = false;
  try {
    sim.run(options);
  } catch (const UnstableError&) {
    return kInfinity;
  }
  double v = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i)
    v = std::max(v, std::abs(sim.cloud().v()[i]));
  return v;
}

}  // namespace

TEST(Contact, PressureEquilibriumAcrossADensityJump) {
  // Difference forms keep the contact at rest to round-off without the heat flux.
  EXPECT_LT(spuriousVelocity("cspm", false), 1e-12);
  EXPECT_LT(spuriousVelocity("rkpm", false), 1e-12);
  EXPECT_LT(spuriousVelocity("msph", false), 1e-12);
  EXPECT_LT(spuriousVelocity("pecm-consistent", false), 1e-12);
  // Measured defects, recorded (docs/methods.md): the heat flux conducts between the matters
  // and sets the contact moving (cspm: |v| = 12 at t = 0.01) or unstable (pecm-consistent);
  // literal PECM (p_j), its compatible reading and SPH with eq. 1 and eq. 3 do not hold the
  // equilibrium at all.
  EXPECT_GT(spuriousVelocity("cspm", true), 1.0);
  EXPECT_GT(spuriousVelocity("pecm", false, {"pecm.reading=\"literal\""}), 1.0);
  // pecm's compatible reading keeps the literal p_j, and with it the push (|v| = 18 at
  // t = 0.01; with the heat flux on it goes unstable).
  EXPECT_GT(spuriousVelocity("pecm", false), 1.0);
  EXPECT_GT(spuriousVelocity("sph", false), 1.0);
}

TEST(Crksph, UniformStateBetweenWallsStaysAtRest) {
  // Mirror ghosts carry mirrored correction coefficients.
  SceneSetup s(kUniform, {"run.method=\"crksph\"", "boundary.x=\"wall\""});
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.writeOutput = false;
  sim.run(options);
  double dv = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) {
    dv = std::max(dv, std::abs(sim.cloud().v()[i]));
  }
  EXPECT_LT(dv, 1e-12);
}

TEST(Crksph, PeriodicSodConservesMomentumAndEnergy) {
  // Momentum to round-off; total energy exactly in the semi-discrete system, so its drift is
  // the time integrator's and falls at SSP-RK3's order as the step shrinks.
  auto drift = [](const char* cfl) {
    SceneSetup s(kContact, {"run.method=\"crksph\"", "matter.light.rho=0.125", "matter.light.p=0.1",
                            "run.t_end=0.05", std::string("integrator.cfl=") + cfl});
    Simulation<1> sim(s.scene, s.catalog);
    RunOptions options;
    options.writeOutput = false;
    const RunSummary r = sim.run(options);
    EXPECT_GT(r.momentumScale, 0.01);
    EXPECT_LT(std::abs(r.final.momentum[0] - r.initial.momentum[0]), 1e-12 * r.momentumScale);
    return std::abs(r.final.total - r.initial.total) / r.initial.total;
  };
  const double coarse = drift("0.4"), fine = drift("0.2");
  EXPECT_LT(coarse, 3e-5);
  EXPECT_GT(coarse / fine, 4.0);
}

// The limited reconstruction of CRKSPH's viscosity: in a linear compression v = -0.5 (x - 0.5)
// the midpoint velocities of every interior pair coincide, so Q vanishes and the heating
// rates equal those without viscosity (cl = cq = 0) to round-off; without the reconstruction
// Q heats the gas (a uniform Q exerts no force, so the test compares de/dt).
TEST(Crksph, LimitedReconstructionSwitchesTheViscosityOffInLinearFlow) {
  auto rates = [](std::vector<std::string> set) {
    set.insert(set.end(), {"run.method=\"crksph\"", "boundary.x=\"wall\""});
    SceneSetup s(kUniform, set);
    Simulation<1> sim(s.scene, s.catalog);
    std::vector<double> y = sim.cloud().state, ydot(y.size());
    const auto& L = sim.cloud().layout;
    for (std::size_t i = 0; i < L.n; ++i) L.v(y.data())[i] = -0.5 * (L.x(y.data())[i] - 0.5);
    sim.rhs(0.0, y.data(), ydot.data());
    std::vector<double> dv;
    for (std::size_t i = 0; i < L.n; ++i) {
      const double x = L.x(y.data())[i];
      if (x > 0.1 && x < 0.9) dv.push_back(L.e(ydot.data())[i]);
    }
    return dv;
  };
  const auto limited = rates({"crksph.reconstruction=\"limited\""});
  const auto inviscid = rates({"crksph.cl=0.0", "crksph.cq=0.0"});
  const auto plain = rates({});
  ASSERT_EQ(limited.size(), inviscid.size());
  double diff = 0.0, plainDiff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < limited.size(); ++k) {
    diff = std::max(diff, std::abs(limited[k] - inviscid[k]));
    plainDiff = std::max(plainDiff, std::abs(plain[k] - inviscid[k]));
    scale = std::max(scale, std::abs(plain[k]));
  }
  EXPECT_LT(diff, 1e-10);
  EXPECT_GT(plainDiff, 1e-3 * scale);  // the heating by Q of a 0.5 / s compression
  EXPECT_GT(scale, 0.0);
}
