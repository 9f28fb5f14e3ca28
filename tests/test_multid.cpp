// Planar problems in 2D and 3D: Sod's tube as a periodic strip (scenes/2d/sod-planar.toml) and
// slab (scenes/3d/sod-planar.toml). Each is a Riemann problem measured against the 1D exact
// solution (RiemannProblem::of accepts regions with the same transverse extent). The flow must
// stay planar to round-off (every particle of a column has the same state, no transverse
// velocity), and the strip's error must equal the 1D run's at the same dx along x.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/base/Errors.hpp"
#include "framework/diagnostics/InterfaceGap.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

std::vector<std::string> withMethod(const std::string& method, std::vector<std::string> set) {
  set.push_back("run.method=\"" + method + "\"");
  return set;
}

// The largest transverse speed against the largest speed along x, and the largest relative
// spread of rho among particles at the same x (a column of the lattice).
template <int D>
std::pair<double, double> planarity(const Simulation<D>& sim) {
  const auto& c = sim.cloud();
  double vx = 0.0, vt = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    vx = std::max(vx, std::abs(c.v()[D * i]));
    for (int k = 1; k < D; ++k) vt = std::max(vt, std::abs(c.v()[D * i + k]));
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      if (std::abs(c.x()[D * i] - c.x()[D * j]) < 1e-9) {
        spread = std::max(spread, std::abs(c.rho()[i] - c.rho()[j]) / c.rho()[i]);
      }
    }
  }
  return {vt / vx, spread};
}

}  // namespace

namespace {

// The tube's L1 rho (scenes/sod.toml with `tube`) and the strip's run (scenes/2d/sod-planar.toml
// with `strip`), which must reach t = 0.2 and stay planar to round-off.
std::pair<double, RunSummary> tubeAndStrip(const std::vector<std::string>& tube,
                                           const std::vector<std::string>& strip) {
  SourceScene one("scenes/sod.toml", tube);
  Simulation<1> line(one.scene, one.catalog);
  const double l1Tube = pecm::test::runWithoutOutput(line).report.errors.l1[0];
  SourceScene two("scenes/2d/sod-planar.toml", strip);
  Simulation<2> sim(two.scene, two.catalog);
  RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_NEAR(r.endTime, 0.2, 1e-12);
  const auto [transverse, spread] = planarity(sim);
  EXPECT_LT(transverse, 1e-9);
  EXPECT_LT(spread, 1e-9);
  return {l1Tube, r};
}

}  // namespace

TEST(PlanarSod, StripMatchesTheOneDimensionalRun) {
  // sph at dx = 1/200: the strip (200 x 5 particles) against the tube, both between walls.
  const std::vector<std::string> set = {"discretization.dx=0.005", "boundary.x=\"wall\""};
  const auto [l1Tube, r] = tubeAndStrip(set, set);
  // Measured: 9.32e-3 against 8.69e-3 (the 2D kernel's wider reach smooths the contact more).
  EXPECT_NEAR(r.report.errors.l1[0] / l1Tube, 1.0, 0.1)
      << r.report.errors.l1[0] << " against " << l1Tube;
}

TEST(PlanarSod, CspmHoldsTheContactWithTheAcousticStateInTheTubeAndTheStrip) {
  // The 2D scene gives cspm the acoustic Riemann state between the two matters. With the mean
  // state the tube's matters interpenetrate (t = 0.13; the strip ends with dE_rel +0.42).
  const std::vector<std::string> set = {"discretization.dx=0.005", "boundary.x=\"wall\"",
                                        "run.method=\"cspm\""};
  std::vector<std::string> mean = set, contact = set;
  mean.push_back("cspm.pair_state=\"mean\"");
  contact.push_back("cspm.pair_state=\"riemann-interface\"");
  SourceScene literal("scenes/sod.toml", mean);
  Simulation<1> crossing(literal.scene, literal.catalog);
  EXPECT_THROW(pecm::test::runWithoutOutput(crossing), UnstableError);
  const auto [l1Tube, r] = tubeAndStrip(contact, set);
  // Measured: 8.44e-3 against the tube's 9.85e-3, dE_rel -3.1e-4.
  EXPECT_LT(r.report.errors.l1[0], 1.1 * l1Tube) << r.report.errors.l1[0] << " vs " << l1Tube;
  EXPECT_LT(r.report.errors.l1[0], 1.0e-2);
  EXPECT_LT(std::abs(r.report.dERel), 1e-3);
}

TEST(PlanarSod, StripStaysPlanarWhenItsKernelsOutgrowThePeriod) {
  // Buffer ends instead of walls: at the buffers' free ends the density falls and h grows, and
  // from t = 0.08 on 2h exceeds the strip's period (0.031 against 0.025). With one periodic
  // image on each side the transverse velocity then jumped from 1e-14 to 2e-3 of v_x by
  // t = 0.12; with the images at 2L that the range needs it stays below 1e-6.
  SourceScene s("scenes/2d/sod-planar.toml",
                {"discretization.dx=0.005", "boundary.x=\"buffer\"", "run.t_end=0.12"});
  Simulation<2> strip(s.scene, s.catalog);
  pecm::test::runWithoutOutput(strip);
  double hMax = 0.0;
  for (std::size_t i = 0; i < strip.cloud().size(); ++i) hMax = std::max(hMax, strip.cloud().h[i]);
  EXPECT_GT(2.0 * hMax, 0.025);
  EXPECT_LT(planarity(strip).first, 1e-6);
}

class PlanarSod : public ::testing::TestWithParam<std::string> {};

// Every method on the strip (dx = 1/200, to t = 0.05) and on a 4 x 4 slab (dx = 1/50, to
// t = 0.04): it runs, stays planar to round-off, and measures finite errors.
TEST_P(PlanarSod, EveryMethodRunsTheStripAndTheSlab) {
  const std::string method = GetParam();
  auto check = [&](auto& sim, double tEnd, const char* what) {
    const RunSummary r = pecm::test::runWithoutOutput(sim);
    EXPECT_NEAR(r.endTime, tEnd, 1e-12) << what;
    const auto [transverse, spread] = planarity(sim);
    EXPECT_LT(transverse, 1e-9) << what;
    // pecm's compatible reading: measured 2.8e-9 on the slab (the strip 5e-15, the literal
    // reading 2e-15 on both). Its Phi acts on approaching pairs, v_ij . x_ij < 0, a sign that
    // round-off decides for some pairs and differently from row to row; with Phi on every pair
    // the slab stays at 3e-15.
    EXPECT_LT(spread, method == "pecm" ? 1e-8 : 1e-9) << what;
    const auto& c = sim.cloud();
    for (std::size_t i = 0; i < c.size(); ++i) ASSERT_GT(c.rho()[i], 0.0) << what << " " << i;
    EXPECT_TRUE(std::isfinite(r.report.errors.l1[0])) << what;
    EXPECT_TRUE(std::isfinite(r.report.dERel)) << what;
  };
  {
    SourceScene s("scenes/2d/sod-planar.toml",
                  withMethod(method, {"discretization.dx=0.005", "run.t_end=0.05"}));
    Simulation<2> sim(s.scene, s.catalog);
    check(sim, 0.05, "strip");
  }
  {
    SourceScene s("scenes/3d/sod-planar.toml",
                  withMethod(method, {"discretization.dx=0.02", "run.t_end=0.04",
                                      "matter.left.region={ x = [0.0, 0.5], y = [0.0, 0.08], "
                                      "z = [0.0, 0.08] }",
                                      "matter.right.region={ x = [0.5, 1.0], y = [0.0, 0.08], "
                                      "z = [0.0, 0.08] }"}));
    Simulation<3> sim(s.scene, s.catalog);
    check(sim, 0.04, "slab");
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, PlanarSod,
                         ::testing::Values("sph", "rkpm", "cspm", "msph", "pecm", "pecm-consistent",
                                           "crksph"),
                         [](const auto& param) {
                           std::string name = param.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

TEST(InterfaceGap, LatticeIsOneAndASeparationIsMeasured) {
  // Two 10 x 8 blocks of a square lattice (spacing 0.1) touching at x = 0; V = dx^2.
  const double dx = 0.1;
  std::vector<double> x, m, rho;
  std::vector<std::int32_t> matter;
  for (int i = -10; i < 10; ++i) {
    for (int j = 0; j < 8; ++j) {
      x.insert(x.end(), {(i + 0.5) * dx, (j + 0.5) * dx});
      matter.push_back(i < 0 ? 0 : 1);
      m.push_back(2.0 * dx * dx);
      rho.push_back(2.0);
    }
  }
  const std::size_t n = matter.size();
  const InterfaceGapTracker tracker(x.data(), matter.data(), n, 2, dx);
  EXPECT_EQ(tracker.size(), 16u);  // the two columns next to x = 0, not the diagonals
  io::SnapshotView s;
  s.n = n;
  s.x = x.data();
  s.m = m.data();
  s.rho = rho.data();
  s.matter = matter.data();
  const auto at0 = tracker.measure(s);
  EXPECT_NEAR(at0.max, 1.0, 1e-12);
  EXPECT_NEAR(at0.mean, 1.0, 1e-12);
  // The right block moves away by half a spacing: every interface particle's gap is 1.5.
  for (std::size_t i = 0; i < n; ++i) {
    if (matter[i] == 1) x[2 * i] += 0.5 * dx;
  }
  const auto apart = tracker.measure(s);
  EXPECT_NEAR(apart.max, 1.5, 1e-12);
  EXPECT_NEAR(apart.mean, 1.5, 1e-12);
  // One particle of the left column pulled back by a spacing: the largest gap is its 2.5.
  x[2 * 72] -= dx;  // i = -1, j = 0 (index (i + 10) * 8 + j)
  const auto one = tracker.measure(s);
  EXPECT_NEAR(one.max, 2.5, 1e-12);
  EXPECT_EQ(one.worst, 72);
  // The right block 6 spacings away: wider than the list's search (4 spacings), found by the
  // scan; the gaps are 6.5, the pulled particle's 7.5, and that of its right partner, whose
  // nearest left particle is now the pulled one's upper neighbour, hypot(6.5, 1).
  for (std::size_t i = 0; i < n; ++i) {
    if (matter[i] == 1) x[2 * i] += 5.0 * dx;
  }
  const auto far = tracker.measure(s);
  EXPECT_GT(6.5, InterfaceGapTracker::kSearchSpacings);
  EXPECT_NEAR(far.max, 7.5, 1e-12);
  EXPECT_NEAR(far.mean, (14 * 6.5 + 7.5 + std::hypot(6.5, 1.0)) / 16.0, 1e-12);
  EXPECT_EQ(far.worst, 72);
}

TEST(InterfaceGap, FreeSidesAreNoPlanarRiemannProblem) {
  // The detonation-driven plate spans the same y range on both sides, but its free face at
  // y = 0.4 lets the flow go two-dimensional: no exact solution, the interface gap instead.
  SourceScene s("scenes/2d/detonation-plate.toml", {"discretization.dx=0.02"});
  Simulation<2> sim(s.scene, s.catalog);
  EXPECT_FALSE(sim.riemannProblem());
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_EQ(r.report.interfaceParticles, 2u * 20u);
  ASSERT_EQ(r.report.gaps.size(), 6u);
  EXPECT_NEAR(r.report.gaps.front(), 1.0, 1e-12);
  EXPECT_GT(r.report.gapMax, 1.0);
  EXPECT_FALSE(r.report.haveExact);
}

TEST(InterfaceGap, PlateRunsWithSphOnlyWhenTheProductsCavitate) {
  // dx = 0.01 (1600 particles). The products' EOS goes into tension 20 % below rho0; allowed,
  // their energy falls to its bound next to the accelerating plate and sph stops at t = 6.6e-6.
  SourceScene cavitating("scenes/2d/detonation-plate.toml",
                         {"discretization.dx=0.01", "run.method=\"sph\""});
  Simulation<2> sim(cavitating.scene, cavitating.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_NEAR(r.endTime, 5e-5, 1e-15);
  EXPECT_GT(r.report.gapMax, 2.0);  // measured 6.9: sph opens the interface
  // ... widest at the end at the free edge, which the products have passed (y = 0.51 > 0.4).
  EXPECT_GT(r.report.interfaceGapFinalAt[1], 0.4);
  EXPECT_TRUE(std::isnan(r.report.interfaceGapFinalAt[2]));
  SourceScene tension("scenes/2d/detonation-plate.toml",
                      {"discretization.dx=0.01", "run.method=\"sph\"",
                       "matter.products.negative_pressure=\"allow\""});
  Simulation<2> literal(tension.scene, tension.catalog);
  EXPECT_THROW(pecm::test::runWithoutOutput(literal), UnstableError);
}

namespace {

// A periodic box in D dimensions at a uniform state moving at a uniform velocity.
std::string periodicBox(int D, const std::string& method, const std::string& lattice) {
  const char* axes[3] = {"x", "y", "z"};
  std::string region, boundary, v;
  for (int a = 0; a < D; ++a) {
    region += std::string(a ? ", " : "") + axes[a] + " = [0.0, 1.0]";
    boundary += std::string(axes[a]) + " = \"periodic\"\n";
    v += std::string(a ? ", " : "") + (a == 0 ? "1.0" : a == 1 ? "0.5" : "-0.25");
  }
  return "[run]\nt_end = 0.05\nmethod = \"" + method + "\"\ndimension = " + std::to_string(D) +
         "\n[discretization]\ndx = " + (D == 2 ? "0.05" : "0.1") + "\nlattice = \"" + lattice +
         "\"\n[output]\nevery = 0.05\n[boundary]\n" + boundary +
         "[[matter]]\nname = \"gas\"\nclass = \"fluid\"\nregion = { " + region +
         " }\nrho = 1.0\np = 1.0\nv = [" + v + "]\neos = { type = \"ideal-gas\", gamma = 1.4 }\n";
}

template <int D>
void expectUniform(const std::string& method, const std::string& lattice) {
  Catalog catalog;
  registerBuiltins(catalog);
  const Scene scene =
      Scene::parse(SceneDocument::fromString(periodicBox(D, method, lattice), "periodic-box.toml"));
  Simulation<D> sim(scene, catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  ASSERT_NEAR(r.endTime, 0.05, 1e-12) << method;
  const auto& c = sim.cloud();
  const double v0[3] = {1.0, 0.5, -0.25};
  double drho = 0.0, dv = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    drho = std::max(drho, std::abs(c.rho()[i] - 1.0));
    for (int a = 0; a < D; ++a) dv = std::max(dv, std::abs(c.v()[D * i + a] - v0[a]));
  }
  EXPECT_LT(drho, 1e-10) << method << " " << lattice;
  EXPECT_LT(dv, 1e-10) << method << " " << lattice;
}

}  // namespace

class PeriodicBox : public ::testing::TestWithParam<const char*> {};

TEST_P(PeriodicBox, UniformFlowStaysUniformIn2DAnd3D) {
  // Every method reproduces a constant state through periodic images along every axis, on the
  // square/cubic lattice and on the hexagonal/fcc one (whose pattern continues across faces).
  expectUniform<2>(GetParam(), "cubic");
  expectUniform<2>(GetParam(), "hexagonal");
  expectUniform<3>(GetParam(), "cubic");
  expectUniform<3>(GetParam(), "hexagonal");
}

INSTANTIATE_TEST_SUITE_P(AllMethods, PeriodicBox,
                         ::testing::Values("sph", "rkpm", "cspm", "msph", "pecm", "pecm-consistent",
                                           "crksph"));
