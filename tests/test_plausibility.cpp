// The checks a scene passes before it runs (framework/run/Plausibility.hpp): each finding is a
// warning naming its key (pecm check, pecm run), and an error with --strict (exit 2, nothing
// written); a region thinner than one kernel support is bad input always. The run-time
// estimate is the CFL step's count times the measured cost per particle and right-hand side.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "framework/run/Plausibility.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SourceScene.hpp"

namespace fs = std::filesystem;
using pecm::test::runPecm;

namespace {

const std::string kSource = std::string(PECM_SOURCE_DIR) + "/";
const std::string kSod = kSource + "scenes/sod.toml";
const std::string kEx4 = kSource + "scenes/paper/ex4.toml";

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "plausibility" / name;
  fs::remove_all(dir);
  return dir;
}

// `pecm check ARGS` warns with `finding` and exits 0; with --strict it exits 2 with it, and
// `pecm run --strict` too, before its output folder exists.
void expectFinding(const std::string& args, const std::string& finding) {
  auto r = runPecm("check " + args);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(finding), std::string::npos) << r.output;
  r = runPecm("check " + args + " --strict");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(finding), std::string::npos) << r.output;
  const fs::path out = freshDir("strict");
  r = runPecm("run " + args + " --strict --quiet --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(finding), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// The mistake of the first hour: a density in g/cm^3 where the EOS's rho0 is in kg/m^3.
TEST(Plausibility, DensityFarFromTheEosReference) {
  expectFinding(kEx4 + " --set matter.metal.eos.rho0=15750 --set matter.metal.rho=15.75",
                "matter.0.rho: the initial density 15.75 kg/m^3 is 0.001 times the EOS's "
                "reference density rho0 = 1.575e+04 kg/m^3");
  // Within a factor of 2 (a shocked or expanded start) it is no finding.
  const auto r = runPecm("check " + kEx4 + " --set matter.metal.eos.rho0=20000 --strict");
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(Plausibility, FewParticlesAcrossARegion) {
  expectFinding(kSod + " --set discretization.dx=0.06",
                "matter.0.region: 8.333 particles across x at dx = 0.06 m, fewer than 10");
}

TEST(Plausibility, AbsurdSoundSpeed) {
  expectFinding(kSod + " --set matter.left.p=1e12 --set boundary.x=\\\"wall\\\"",
                "matter.0.eos: the initial sound speed is 1.183e+06 m/s, above 1e5 m/s");
}

TEST(Plausibility, BuffersSizedForAShorterTime) {
  expectFinding(kSod + " --set boundary.buffer_time=0.1",
                "boundary.buffer_time: the buffers are sized for t = 0.1 s, before t_end = 0.2 s");
}

TEST(Plausibility, AnHoursLongRun) {
  expectFinding(kSod + " --set discretization.dx=2e-6",
                "discretization.dx: the run would take about");
}

// Metres for millimetres: 16 particles, every error NaN and exit 0 before; now bad input that
// says which dx would do.
TEST(Plausibility, ARegionThinnerThanAKernelSupportIsBadInput) {
  const fs::path out = freshDir("thin");
  for (const std::string& command : {std::string("check "), "run --quiet --out " + out.string()}) {
    const auto r = runPecm(command + " " + kEx4 + " --set discretization.dx=2");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("matter.0.region: is 0.5 lattice spacings across x at dx = 2 m, "
                            "thinner than one kernel support (3 spacings): give dx <= 0.3333 m"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// Sod at dx = 0.01: the left state's c = sqrt(1.4) is the fastest signal; the estimate counts
// t_end / (cfl h / (2.2 c)) steps of three right-hand sides at sph's 1D cost.
TEST(Plausibility, TheRunTimeEstimate) {
  pecm::test::SourceScene s("scenes/sod.toml", {"discretization.dx=0.01"});
  pecm::Simulation<1> simulation(s.scene, s.catalog);
  const pecm::Plausibility p = pecm::checkPlausibility(simulation, s.scene);
  EXPECT_TRUE(p.findings.empty());
  const double dt = 0.5 * 1.5 * 0.01 / (2.2 * std::sqrt(1.4));
  EXPECT_EQ(p.estimate.steps, std::ceil(0.2 / dt));
  EXPECT_EQ(p.estimate.rhsPerStep, 3.0);
  EXPECT_EQ(p.estimate.particles, simulation.cloud().size());
  EXPECT_DOUBLE_EQ(p.estimate.seconds, p.estimate.steps * 3.0 *
                                           static_cast<double>(p.estimate.particles) *
                                           pecm::estimatedCostNs("sph", 1) * 1e-9);
  const auto r = runPecm("check " + kSod);
  EXPECT_NE(r.output.find("run time: about "), std::string::npos) << r.output;
}
