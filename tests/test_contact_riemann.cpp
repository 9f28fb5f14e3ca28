// The acoustic pair Riemann state (physics/common/AcousticRiemann.hpp, Parshikov & Medin 2002)
// and what it does at the paper's strongest density ratio, example 5 (gas : metal = 1 : 1e4 on
// equal spacing).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "framework/base/Errors.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::runWithoutOutput;

namespace {

using V1 = Vec<1>;
V1 v1(double a) {
  return V1::Constant(a);
}

// Example 5 at dx = 2 mm with `method`: expects the run with the option `alternative` to stop
// (UnstableError), and returns the run with the scene's own settings.
RunSummary exampleFiveStopsWith(const std::string& method, const std::string& alternative,
                                const std::string& reading = "") {
  std::vector<std::string> coarse = {"discretization.dx=2e-3", "run.method=\"" + method + "\""};
  if (!reading.empty()) coarse.push_back(reading);
  auto other = coarse;
  other.push_back(alternative);
  EXPECT_THROW(runWithoutOutput("scenes/paper/ex5.toml", other), UnstableError) << alternative;
  return runWithoutOutput("scenes/paper/ex5.toml", coarse);
}

}  // namespace

// Equal states at rest: the pair state is the state itself.
TEST(AcousticRiemann, UniformStateIsItsOwnPairState) {
  const auto s = acousticPairState<1>(v1(-1e-3), 1e-3, v1(5.0), v1(5.0), 2e5, 2e5, 400.0, 400.0);
  EXPECT_DOUBLE_EQ(s.p, 2e5);
  EXPECT_DOUBLE_EQ(s.v[0], 5.0);
}

// Swapping i and j gives the same P* and v*: the pair force 2 P* (grad W_ij) stays antisymmetric
// and the pair's work splits into -F . (v_i - v*) and -F . (v_j - v*) with nothing left over.
TEST(AcousticRiemann, PairStateIsSymmetricInTheTwoParticles) {
  const Vec<2> xij(0.7e-3, -0.4e-3);
  const Vec<2> vi(120.0, -30.0), vj(-80.0, 45.0);
  const double r = xij.norm();
  const auto a = acousticPairState<2>(xij, r, vi, vj, 3e9, 1e6, 5.6e7, 1.2e3);
  const auto b = acousticPairState<2>(Vec<2>(-xij), r, vj, vi, 1e6, 3e9, 1.2e3, 5.6e7);
  EXPECT_NEAR(a.p, b.p, 1e-12 * std::abs(a.p));
  EXPECT_NEAR((a.v - b.v).norm(), 0.0, 1e-12 * a.v.norm());
}

// Example 5's pair at the contact at t = 0: gas (i, left; rho 1.575, c 760, p 0) and metal (j,
// right; rho 15750, c 2520, p 2e10). The gas sees P* = Z_g p_m / (Z_g + Z_m) (= 6.0e5 Pa, exact
// contact pressure 7.2e5) and the contact moves at U* = -p_m / (Z_g + Z_m) (= -504 m/s, exact
// -431), not the metal's 20 GPa.
TEST(AcousticRiemann, LightSideSeesTheImpedanceWeightedPressure) {
  const double Zg = 1.575 * 760.0, Zm = 15750.0 * 2520.0;
  const auto s = acousticPairState<1>(v1(-1e-3), 1e-3, v1(0.0), v1(0.0), 0.0, 2e10, Zg, Zm);
  EXPECT_NEAR(s.p, Zg * 2e10 / (Zg + Zm), 1e-9 * s.p);
  EXPECT_NEAR(s.p, 6.03e5, 0.01e5);
  EXPECT_NEAR(s.v[0], -2e10 / (Zg + Zm), 1e-9);
  EXPECT_NEAR(s.v[0], -504.0, 1.0);
}

// Compression raises P* by Z_i Z_j (u_i - u_j)/(Z_i + Z_j) (the scheme's dissipation); a pair
// separating faster than its pressure can hold is a cavity (P* = 0); a separating pair of equal
// impedance keeps the mean pressure (no dissipation in expansion).
TEST(AcousticRiemann, CompressionDissipatesAndCavitiesHaveZeroPressure) {
  const double Z = 2400.0 * 6000.0;
  const auto squeeze = acousticPairState<1>(v1(-1e-3), 1e-3, v1(50.0), v1(-50.0), 1e9, 1e9, Z, Z);
  EXPECT_NEAR(squeeze.p, 1e9 + 0.5 * Z * 100.0, 1e-6);
  const auto apart = acousticPairState<1>(v1(-1e-3), 1e-3, v1(-3000.0), v1(3000.0), 1e9, 3e9, Z, Z);
  EXPECT_NEAR(apart.p, 2e9, 1e-6);
  EXPECT_NEAR(apart.v[0], -1e9 / Z, 1e-9);  // 2e9 Pa pushes the contact towards i
}

// Example 5 at dx = 2 mm: with the mean pair state plain SPH stops (the light gas particles next
// to the metal leave the EOS's admissible range within the first steps); with the Riemann state
// between the two matters (the scene's choice) it reaches t_end, keeps the contact closed, and
// conserves momentum to round-off and energy to the integrator's error.
TEST(AcousticRiemann, ExampleFiveNeedsTheContactState) {
  const RunSummary r = exampleFiveStopsWith("sph", "sph.pair_state=\"mean\"");
  EXPECT_NEAR(r.endTime, 5e-5, 1e-12);
  EXPECT_LT(r.report.errors.l1[0], 6.0);  // L1 rho, kg/m^3 (measured 2.31 at dx = 1 mm)
  EXPECT_LT(r.report.gapMax, 1.2);
  EXPECT_LT(r.report.dPRel, 1e-13);
  EXPECT_LT(std::abs(r.report.dERel), 1e-5);
}

// The Riemann state on every pair is still exactly conservative for SPH and CRKSPH (P* and v*
// are symmetric in the pair): example 1, two streams separating at 6 km/s.
TEST(AcousticRiemann, EveryPairRiemannStateConserves) {
  for (const char* method : {"sph", "crksph"}) {
    const std::string m = method;
    const RunSummary r = runWithoutOutput(
        "scenes/paper/ex1.toml",
        {"discretization.dx=2e-3", "run.method=\"" + m + "\"", m + ".pair_state=\"riemann\""});
    EXPECT_NEAR(r.endTime, 5e-5, 1e-12) << m;
    EXPECT_LT(r.report.dPRel, 1e-13) << m;
    EXPECT_LT(std::abs(r.report.dERel), 1e-6) << m;
    EXPECT_LT(r.report.gapMax, 1.5) << m;  // measured 1.34 (sph), 1.00 (crksph)
  }
}

// PECM's heat flux H_ij . grad W: with the paper's RK-corrected gradient (order 2, whose x . grad
// W^R changes sign within the support) the 3e5 J/kg jump at example 5's contact drives the second
// gas particle to e < 0 within nanoseconds (anti-diffusion); with the kernel gradient (x . grad W
// <= 0, heat flows from hot to cold only; the default) PECM runs example 5 to t_end.
TEST(AcousticRiemann, PecmHeatFluxNeedsAMonotoneGradient) {
  // (The literal reading: the compatible one refuses the RK heat gradient.)
  const RunSummary r =
      exampleFiveStopsWith("pecm", "pecm.heat_gradient=\"rkpm\"", "pecm.reading=\"literal\"");
  EXPECT_NEAR(r.endTime, 5e-5, 1e-12);
  EXPECT_LT(r.report.errors.l1[0], 20.0);  // L1 rho (measured 8.32 at dx = 1 mm)
}
