// Sedov 2D with PECM and CRKSPH: each runs to t_end only with its scene's reading (PECM's
// viscous work on the kernel gradient, CRKSPH's split scaled by the colder energy), and stops
// with the default one; under density summation neither integrates a continuity rate
// (docs/multid.md, docs/methods.md). Runs of 5-6 s: labelled with the sweep (not under the
// sanitizers).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

// Sedov 2D at dx = 0.02 with `method`: with the `literal` reading the run must stop on its
// step collapse; with the scene's reading it must reach t_end, whose summary is returned.
RunSummary sedovStopsUnlessTheSceneReading(const std::string& method, const std::string& literal) {
  const std::vector<std::string> base{"discretization.dx=0.02", "run.method=\"" + method + "\""};
  std::vector<std::string> withLiteral = base;
  withLiteral.push_back(literal);
  SourceScene printed("scenes/2d/sedov.toml", withLiteral);
  Simulation<2> stops(printed.scene, printed.catalog);
  EXPECT_THROW(pecm::test::runWithoutOutput(stops), UnstableError);
  SourceScene s("scenes/2d/sedov.toml", base);
  Simulation<2> sim(s.scene, s.catalog);
  RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_NEAR(r.endTime, 0.3, 1e-12);
  // Under density summation the hydro module adds no continuity rate: the state's rho stays
  // the initial 1 (the summed density is what the run uses).
  const double* rho = sim.cloud().rho();
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) EXPECT_EQ(rho[i], 1.0) << i;
  return r;
}

}  // namespace

TEST(RadialRuns, PecmSedovRunsWithTheKernelViscousWork) {
  // The scene's viscous_work = "kernel": Pi/2 u . grad W only heats. As printed (Pi/2 on the
  // order-2 corrected gradient) an ambient particle next to the hot spot is cooled below e = 0
  // and the step collapses at t = 3.3e-4.
  const RunSummary r = sedovStopsUnlessTheSceneReading("pecm", "pecm.viscous_work=\"rkpm\"");
  // Measured: shock 0.4404 (-19.9 %), dE_rel -0.655: PECM does not conserve energy here.
  EXPECT_NEAR(r.report.radial.shockRadius, 0.4404, 0.005);
}

TEST(RadialRuns, CrksphSedovRunsWithTheSplitScaledByTheColderEnergy) {
  // The scene's split_scale = "smaller". With the default scale the ambient particle beside the
  // hot spot pays 4.5 % of each cooling pair's work and the step collapses at t = 3e-6.
  const RunSummary r = sedovStopsUnlessTheSceneReading("crksph", "crksph.split_scale=\"sum\"");
  const RadialReport& q = r.report.radial;
  EXPECT_NEAR(q.shockRadius / q.shockRadiusExact, 1.0, 0.06) << q.shockRadius;  // +4.8 %
  EXPECT_LT(std::abs(r.report.dERel), 1e-3);                                    // measured -1.3e-4
}
