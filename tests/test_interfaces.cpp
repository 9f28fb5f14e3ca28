// Multi-material interfaces of the paper's examples at a coarse resolution: which discrete
// forms hold a density jump under a pressure jump, and how a run whose step collapses stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/base/Errors.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::runWithoutOutput;
using pecm::test::SourceScene;

namespace {

// Example 4 with `method` and `forms`: the velocity of the first particle to the right of x = 0
// (the first products particle) after `t` seconds.
double firstRightVelocity(const std::string& method, const std::vector<std::string>& forms,
                          const std::string& t) {
  std::vector<std::string> set = {"run.method=\"" + method + "\"", "discretization.dx=1e-3",
                                  "run.t_end=" + t, "output.every=" + t};
  set.insert(set.end(), forms.begin(), forms.end());
  SourceScene l("scenes/paper/ex4.toml", set);
  Simulation<1> sim(l.scene, l.catalog);
  runWithoutOutput(sim);
  const auto& c = sim.cloud();
  std::size_t best = c.size();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.x()[i] > 0.0 && (best == c.size() || c.x()[i] < c.x()[best])) best = i;
  }
  return c.v()[best];
}

}  // namespace

// Example 4: products (right, p = 35 GPa, rho = 2470) push metal (left, rho = 15750). The
// first products particle must move left, towards the metal. With a consistent (RK) gradient
// the symmetric momentum form sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W^R approximates
// grad(p/rho) + (p/rho^2) grad(rho), two large terms of opposite sign at the jump, and drives it
// right, away from the metal: the interface opens within the first steps (measured +359 m/s
// after one step, 1.5e-8 s, at dx = 1 mm). The difference form (1/rho_i) sum V_j (p_j - p_i)
// grad W^R, rkpm's default, moves it left.
TEST(Interface, SymmetricFormWithCorrectedGradientOpensTheContact) {
  const std::vector<std::string> symmetric = {"rkpm.continuity=\"mass\"",
                                              "rkpm.momentum_form=\"symmetric\"",
                                              "rkpm.energy_form=\"symmetric\""};
  EXPECT_GT(firstRightVelocity("rkpm", symmetric, "3e-8"), 100.0);
  EXPECT_LT(firstRightVelocity("rkpm", {}, "3e-8"), -100.0);
  EXPECT_LT(firstRightVelocity("msph", {}, "3e-8"), -100.0);
}

// The ideal reading of example 4 with plain SPH and eq. 1 (mass continuity; the scene's default is
// volume continuity): the first products particle streams away from the metal and expands to
// nothing; the step collapses and the run stops with a message that names the particle, its
// matter and the limit that collapsed.
TEST(Interface, CollapsingStepStopsWithTheParticleNamed) {
  try {
    runWithoutOutput("scenes/paper/ex4-ideal.toml",
                     {"discretization.dx=2e-3", "run.method=\"sph\"", "sph.continuity=\"mass\""});
    FAIL() << "expected the step to collapse";
  } catch (const UnstableError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("time step collapsed"), std::string::npos) << what;
    EXPECT_NE(what.find("matter 'products'"), std::string::npos) << what;
    EXPECT_NE(what.find("limit of particle"), std::string::npos) << what;
  }
}

// With volume continuity and the difference forms rkpm runs the ideal reading to t_end and
// opens the contact by about two spacings (gap_max 2.17 at dx = 2 mm): the interface
// separation of the paper's Figs. 1-3, which the comparison reports.
TEST(Interface, RkpmRunsExampleFourAndShowsTheSeparation) {
  const RunSummary r = runWithoutOutput("scenes/paper/ex4-ideal.toml",
                                        {"discretization.dx=2e-3", "run.method=\"rkpm\""});
  EXPECT_NEAR(r.endTime, 5e-5, 1e-12);
  EXPECT_GT(r.report.gapMax, 1.5);
  EXPECT_LT(r.report.gapMax, 3.0);
  EXPECT_LT(r.report.errors.l1[0], 70.0);  // L1 rho, kg/m^3 (measured 56.7)
}

// Example 1 (two streams separating at 6 km/s) with CRKSPH: with the pair work split equally a
// particle next to the centre pays half of the pair's expansion work, loses all its internal
// energy and the step collapses (t = 1.1e-6 s at dx = 2 mm); the mass- and energy-weighted split
// (the hotter particle pays for cooling, the colder gains from heating) runs to t_end and keeps
// total energy to the integrator's error.
TEST(Interface, CrksphWorkSplitDecidesExampleOne) {
  auto run = [](const char* split) {
    return runWithoutOutput("scenes/paper/ex1.toml",
                            {"discretization.dx=2e-3", "run.method=\"crksph\"",
                             std::string("crksph.work_split=\"") + split + "\""});
  };
  EXPECT_THROW(run("equal"), UnstableError);
  const RunSummary r = run("energy-weighted");
  EXPECT_NEAR(r.endTime, 5e-5, 1e-12);
  EXPECT_LT(std::abs(r.report.dERel), 1e-6);  // measured -2.3e-7
  EXPECT_LT(r.report.errors.l1[0], 12.0);     // L1 rho, measured 9.53 kg/m^3
  EXPECT_LT(r.report.gapMax, 1.05);
}
