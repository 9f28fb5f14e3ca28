// Radial reference problems in 2D and 3D (framework/exact/RadialProblem.hpp): Noh's implosion
// and Sedov's blast, found from the scene, with walls through the center as symmetry planes.
// The problems' numbers against their closed forms, then coarse runs against the issue's
// thresholds: Sedov 2D shock radius within 3 % (Noh's run: tests/test_noh_run.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/diagnostics/RadialMetrics.hpp"
#include "framework/exact/RadialProblem.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

TEST(NohSolution, JumpAndPreShockDensity) {
  for (int j = 1; j <= 3; ++j) {
    const NohSolution noh(j, 5.0 / 3.0, 1.0, 1.0);
    EXPECT_NEAR(noh.shockRadius(0.6), 0.2, 1e-15);
    EXPECT_NEAR(noh.postShockDensity(), std::pow(4.0, j), 1e-12);
    EXPECT_NEAR(noh.at(0.2 * (1.0 + 1e-12), 0.6).rho, std::pow(4.0, j - 1), 1e-9);
    const FluidState inside = noh.at(0.1, 0.6);
    EXPECT_EQ(inside.u, 0.0);
    EXPECT_NEAR(inside.p, (2.0 / 3.0) * std::pow(4.0, j) * 0.5, 1e-12);
    // Mass: the gas that started within r0 = R + u0 t is, at t, inside R (behind the shock) or
    // between R and r0 - u0 t... all of it behind the shock when r0 = R + u0 t: for j = 2,
    // rho2 R^2 = rho0 (R + t)^2: 16 (0.2)^2 = 0.64 = 0.8^2.
  }
  const NohSolution cyl(2, 5.0 / 3.0, 1.0, 1.0);
  EXPECT_NEAR(cyl.postShockDensity() * 0.2 * 0.2, (0.2 + 0.6) * (0.2 + 0.6), 1e-12);
}

TEST(RadialProblem, NohSceneIsFoundWithItsSymmetryPlanes) {
  SourceScene s("scenes/2d/noh.toml");
  Simulation<2> sim(s.scene, s.catalog);
  ASSERT_TRUE(sim.radialProblem());
  const RadialProblem& p = *sim.radialProblem();
  EXPECT_EQ(p.kind(), RadialProblem::Kind::Noh);
  EXPECT_EQ(p.symmetryPlanes(), 2);
  EXPECT_NEAR(p.inscribedRadius(), 1.2, 1e-9);
  EXPECT_NEAR(p.postShockDensity(0.6), 16.0, 1e-12);
  // r_in - t - 2 kernel radii (2 * 2 * 1.5 dx = 0.06).
  EXPECT_NEAR(p.measureRadius(0.6), 1.2 - 0.6 - 0.06, 1e-9);
  EXPECT_FALSE(sim.riemannProblem());
}

TEST(RadialProblem, SedovEnergyCountsTheMirrorImages) {
  // The quadrant's hot spot holds 1/4 of E = 1: the exact shock is the full blast's.
  SourceScene s("scenes/2d/sedov.toml");
  Simulation<2> sim(s.scene, s.catalog);
  ASSERT_TRUE(sim.radialProblem());
  const RadialProblem& p = *sim.radialProblem();
  EXPECT_EQ(p.kind(), RadialProblem::Kind::Sedov);
  EXPECT_EQ(p.symmetryPlanes(), 2);
  const SedovSolution full(2, 1.4, 1.0, 1.0);
  EXPECT_NEAR(p.shockRadius(0.3), full.shockRadius(0.3), 1e-12);
  EXPECT_NEAR(p.shockRadius(0.3), std::pow(0.09 / 0.984074016880, 0.25), 1e-9);
  EXPECT_NEAR(p.inscribedRadius(), 1.0, 1e-9);
  // Without the walls at x = 0 and y = 0 the hot spot is the whole blast.
  SourceScene free("scenes/2d/sedov.toml", {"boundary.x=[\"free\", \"wall\"]"});
  Simulation<2> one(free.scene, free.catalog);
  EXPECT_EQ(one.radialProblem()->symmetryPlanes(), 1);
  EXPECT_NEAR(one.radialProblem()->shockRadius(0.3),
              SedovSolution(2, 1.4, 1.0, 0.5).shockRadius(0.3), 1e-12);
}

TEST(RadialProblem, MetricsRadiusNeedsARadialProblem) {
  try {
    SourceScene s("scenes/sod.toml", {"metrics.radius=0.3"});
    Simulation<1> sim(s.scene, s.catalog);
    FAIL() << "metrics.radius accepted in a Riemann problem";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is for radial problems"), std::string::npos) << e.what();
  }
}

TEST(RadialRuns, SedovTwoDimensionalCoarse) {
  // sph at dx = 0.02 (2500 particles); measured: shock radius +3.9 % (+2.2 % at the scene's
  // dx = 0.01, within the 3 % asked). Before the walls reflected crossing particles the run lost
  // 5.3 % of its energy through the symmetry planes and its shock sat at +2.7 %.
  SourceScene s("scenes/2d/sedov.toml", {"discretization.dx=0.02"});
  Simulation<2> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  ASSERT_NEAR(r.endTime, 0.3, 1e-12);
  const RadialReport& q = r.report.radial;
  EXPECT_EQ(r.report.exact, "sedov");
  EXPECT_NEAR(q.shockRadiusExact, 0.5499, 1e-4);
  EXPECT_NEAR(q.shockRadius / q.shockRadiusExact, 1.0, 0.045) << q.shockRadius;
  EXPECT_GT(q.plateauRho, 2.5);               // the smeared peak of the jump to 6
  EXPECT_LT(std::abs(r.report.dERel), 1e-3);  // measured -9.7e-5
}

// The 3 % at the scene's own resolution (dx = 0.01, 10000 particles): measured +2.2 %,
// dE_rel -9.7e-5 (a whole run: labelled long).
TEST(RadialRuns, SedovTwoDimensionalAtTheScenesResolution) {
  SourceScene s("scenes/2d/sedov.toml", {});
  Simulation<2> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  const RadialReport& q = r.report.radial;
  EXPECT_NEAR(q.shockRadius / q.shockRadiusExact, 1.0, 0.03) << q.shockRadius;
  EXPECT_LT(std::abs(r.report.dERel), 1e-3);
}

// The symmetry planes do no work: the corner particle of the hot spot, whose h is many times
// its distance to the walls, drifted through them (its image's repulsion dW/dr(2d) vanishes as
// d/h -> 0) and lost its image, and the quadrant lost 4.9 % (sph) and 6.0 % (sph-gradh) of its
// energy at dx = 0.04. A wall now reflects a particle that crossed it and keeps its image while
// it is beyond.
TEST(RadialRuns, SymmetryWallsConserveTheBlastsEnergy) {
  for (const char* method : {"sph", "sph-gradh"}) {
    SourceScene s("scenes/2d/sedov.toml",
                  {"discretization.dx=0.04", "matter.0.hot_spot.radius=0.05",
                   std::string("run.method=\"") + method + "\""});
    Simulation<2> sim(s.scene, s.catalog);
    const RunSummary r = pecm::test::runWithoutOutput(sim);
    ASSERT_NEAR(r.endTime, 0.3, 1e-12) << method;
    EXPECT_LT(std::abs(r.report.dERel), 1e-3) << method;  // measured 1.3e-4 and -9.3e-5
    const auto& c = sim.cloud();
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_GE(c.x()[2 * i], 0.0) << method << " " << i;
      EXPECT_GE(c.x()[2 * i + 1], 0.0) << method << " " << i;
    }
  }
}

// With its walls the quadrant is the full box's blast: the same shock and peak as the blast
// of four times the energy in [-1, 1]^2 (sph, dx = 0.04; measured radii 0.5939 and 0.5939,
// peaks 2.7286 and 2.7282; before the walls reflected the quadrant's were 0.5922 and 2.7158).
TEST(RadialRuns, TheQuadrantIsTheFullBoxsBlast) {
  const std::vector<std::string> coarse{"discretization.dx=0.04", "matter.0.hot_spot.radius=0.05"};
  std::vector<std::string> full = coarse;
  full.push_back("matter.0.region={ x = [-1.0, 1.0], y = [-1.0, 1.0] }");
  full.push_back("matter.0.hot_spot.energy=1.0");
  auto run = [](const std::vector<std::string>& overrides) {
    SourceScene s("scenes/2d/sedov.toml", overrides);
    Simulation<2> sim(s.scene, s.catalog);
    return pecm::test::runWithoutOutput(sim);
  };
  const RunSummary q = run(coarse), f = run(full);
  EXPECT_NEAR(q.report.radial.shockRadius / f.report.radial.shockRadius, 1.0, 1e-3);
  EXPECT_NEAR(q.report.radial.plateauRho / f.report.radial.plateauRho, 1.0, 1e-3);
  EXPECT_LT(std::abs(f.report.dERel), 1e-3);
}

namespace {

// Particles on the x axis of Noh's quadrant at t = 0.6, every 0.005 out to the measured radius,
// with density rho(r) and the exact state otherwise.
RadialReport nohProfile(const RadialProblem& p, double (*rho)(double)) {
  std::vector<double> x, v, d, e, pr, m;
  for (double r = 0.0025; r < p.measureRadius(0.6); r += 0.005) {
    x.insert(x.end(), {r, 0.0});
    v.insert(v.end(), {0.0, 0.0});
    d.push_back(rho(r));
    e.push_back(0.5);
    pr.push_back(0.0);
    m.push_back(1e-4);
  }
  io::SnapshotView s;
  s.time = 0.6;
  s.n = d.size();
  s.x = x.data();
  s.v = v.data();
  s.rho = d.data();
  s.e = e.data();
  s.p = pr.data();
  s.m = m.data();
  return radialErrors(p, s, 2, 0.01);
}

}  // namespace

TEST(RadialMetrics, ShockRadiusAtTheHalfHeightOrNoneWithoutACrossing) {
  SourceScene s("scenes/2d/noh.toml");
  Simulation<2> sim(s.scene, s.catalog);
  const RadialProblem& p = *sim.radialProblem();
  // A jump from 16 to 4 at r = 0.23, then 1 + t/r: the crossing of (4 + 16)/2 is at the jump.
  const RadialReport jump = nohProfile(p, [](double r) { return r < 0.23 ? 16.0 : 1.0 + 0.6 / r; });
  EXPECT_NEAR(jump.shockRadius, 0.23, 0.01);
  EXPECT_NEAR(jump.plateauRho, 16.0, 1e-12);
  // A profile that stays above half height out to the edge of the ball has no shock in it.
  const RadialReport none = nohProfile(p, [](double) { return 16.0; });
  EXPECT_TRUE(std::isnan(none.shockRadius)) << none.shockRadius;
}
