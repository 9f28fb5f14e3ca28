// 2D runs that reach t_end only with their scene's reading of a method, and stop with the
// method's default one (docs/multid.md, docs/methods.md): Sedov with PECM (viscous work on the
// kernel gradient) and CRKSPH (the work split scaled by the colder energy), where under density
// summation neither integrates a continuity rate; the detonation-driven plate with CSPM (the
// acoustic Riemann state on every pair). Runs of 4, 6 and 24 s (Release, one thread, while
// the rest of the suite ran beside them): labelled with the sweep (not under the sanitizers).
// Also: the eta a scene gets from its method and dimension when it does not set h_over_dx.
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

TEST(PlateRuns, CspmRunsThePlateWithTheRiemannStateOnEveryPair) {
  // dx = 5 mm (6400 particles). With the Riemann state at the contact only (ex4's reading) a
  // metal particle at the plate's free corner expands to rho = 3000 (of 15750), its energy falls
  // below the EOS's bound c^2 >= 0 and the step collapses at t = 4.5e-5.
  SourceScene contactOnly("scenes/2d/detonation-plate.toml",
                          {"run.method=\"cspm\"", "cspm.pair_state=\"riemann-interface\""});
  Simulation<2> stops(contactOnly.scene, contactOnly.catalog);
  EXPECT_THROW(pecm::test::runWithoutOutput(stops), UnstableError);
  SourceScene s("scenes/2d/detonation-plate.toml", {"run.method=\"cspm\""});
  Simulation<2> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_NEAR(r.endTime, 5e-5, 1e-15);
  // Measured: gap 10.3 spacings at its widest (the corner), mean 0.88 at the end, dE -5.0e-2.
  EXPECT_GT(r.report.gapMax, 2.0);
  EXPECT_LT(std::abs(r.report.dERel), 0.1);
}

// eta where a scene does not set h_over_dx (docs/decisions.md, "The default eta"): 1.5 in 1D and
// 2D; in 3D 1.0 for the SPH family and 1.5 for the corrected kernels; `--explain` says so.
TEST(Scenes, TheDefaultEtaDependsOnTheMethodInThreeDimensions) {
  const std::string text = R"(
[run]
t_end = 0.1
dimension = 3
[discretization]
dx = 0.25
[[matter]]
name = "gas"
class = "fluid"
region = { x = [0.0, 1.0], y = [0.0, 1.0], z = [0.0, 1.0] }
rho = 1.0
p = 1.0
v = [0.0, 0.0, 0.0]
eos = { type = "ideal-gas", gamma = 1.4 }
)";
  for (const auto& [method, eta] : std::vector<std::pair<std::string, double>>{{"sph", 1.0},
                                                                               {"sph-gradh", 1.0},
                                                                               {"gsph", 1.0},
                                                                               {"pecm", 1.0},
                                                                               {"rkpm", 1.5},
                                                                               {"cspm", 1.5},
                                                                               {"msph", 1.5},
                                                                               {"crksph", 1.5}}) {
    pecm::test::TextScene t(text, {"run.method=\"" + method + "\""});
    EXPECT_DOUBLE_EQ(t.scene.hOverDx, eta) << method;
    EXPECT_TRUE(t.scene.hOverDxDefault) << method;
  }
  pecm::test::TextScene sph(text, {"run.method=\"sph\""});
  Simulation<3> sim(sph.scene, sph.catalog);
  EXPECT_NE(sim.explain().find("eta = h_over_dx = 1 (the default of sph in 3D)"), std::string::npos)
      << sim.explain();
  pecm::test::TextScene flat(
      text, {"run.dimension=2", "matter.0.region={ x = [0.0, 1.0], y = [0.0, 1.0] }",
             "matter.0.v=[0.0, 0.0]"});
  EXPECT_DOUBLE_EQ(flat.scene.hOverDx, 1.5);
  pecm::test::TextScene set(text, {"discretization.h_over_dx=1.3"});
  EXPECT_DOUBLE_EQ(set.scene.hOverDx, 1.3);
  EXPECT_FALSE(set.scene.hOverDxDefault);
}
