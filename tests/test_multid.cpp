// Planar problems in 2D and 3D: Sod's tube as a periodic strip (scenes/2d/sod-planar.toml) and
// slab (scenes/3d/sod-planar.toml). Each is a Riemann problem measured against the 1D exact
// solution (RiemannProblem::of accepts regions with the same transverse extent). The flow must
// stay planar to round-off (every particle of a column has the same state, no transverse
// velocity), and the strip's error must equal the 1D run's at the same dx along x.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/core/Errors.hpp"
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

TEST(PlanarSod, StripMatchesTheOneDimensionalRun) {
  // sph at dx = 1/200: the strip (200 x 5 particles) against the tube, both between walls.
  const std::vector<std::string> set = {"discretization.dx=0.005", "boundary.x=\"wall\""};
  SourceScene one("scenes/sod.toml", set);
  Simulation<1> tube(one.scene, one.catalog);
  const double l1Tube = pecm::test::runWithoutOutput(tube).report.errors.l1[0];
  SourceScene two("scenes/2d/sod-planar.toml", set);
  Simulation<2> strip(two.scene, two.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(strip);
  EXPECT_NEAR(r.endTime, 0.2, 1e-12);
  const auto [transverse, spread] = planarity(strip);
  EXPECT_LT(transverse, 1e-9);
  EXPECT_LT(spread, 1e-9);
  // Measured: 9.32e-3 against 8.69e-3 (the 2D kernel's wider reach smooths the contact more).
  EXPECT_NEAR(r.report.errors.l1[0] / l1Tube, 1.0, 0.1)
      << r.report.errors.l1[0] << " against " << l1Tube;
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
    EXPECT_LT(spread, 1e-9) << what;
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
