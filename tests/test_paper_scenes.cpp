// Every method runs every paper scene to t_end at dx = 1 mm (issue: the method family): one case
// per (method, scene). A run that leaves the EOS's admissible range, writes a non-finite value or
// whose step collapses throws UnstableError and fails its case; the density stays positive and
// the totals finite. The runs the particle-order guard stops are listed and must stop with it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "framework/base/Errors.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

class PaperScene : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

// The runs the particle-order guard stops at 1 mm (docs/stability.md): particles pass their
// neighbours by more than half a smoothing length.
bool stopsAtOneMillimetre(const std::string& method, const std::string& scene) {
  return (method == "cspm" && scene == "ex4-ideal") || (method == "crksph" && scene == "ex5-ideal");
}

TEST_P(PaperScene, RunsToTheEndAtOneMillimetre) {
  const auto [method, scene] = GetParam();
  SourceScene s(std::string("scenes/paper/") + scene + ".toml",
                {"discretization.dx=1e-3", std::string("run.method=\"") + method + "\""});
  Simulation<1> sim(s.scene, s.catalog);
  if (stopsAtOneMillimetre(method, scene)) {
    try {
      pecm::test::runWithoutOutput(sim);
      FAIL() << "the run was expected to stop (particles passing each other)";
    } catch (const UnstableError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("particles passed each other"), std::string::npos) << what;
      EXPECT_NE(what.find("smoothing lengths right of"), std::string::npos) << what;
    }
    return;
  }
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_NEAR(r.endTime, 5e-5, 1e-12);
  const auto& c = sim.cloud();
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_GT(c.rho()[i], 0.0) << "particle " << i;
    ASSERT_TRUE(std::isfinite(c.e()[i]) && std::isfinite(c.v()[i])) << "particle " << i;
  }
  EXPECT_TRUE(std::isfinite(r.report.dERel));
  EXPECT_TRUE(std::isfinite(r.report.errors.l1[0]));
}

INSTANTIATE_TEST_SUITE_P(AllMethods, PaperScene,
                         ::testing::Combine(::testing::Values("sph", "rkpm", "cspm", "msph", "pecm",
                                                              "pecm-consistent", "crksph"),
                                            ::testing::Values("ex1", "ex2", "ex3", "ex4",
                                                              "ex4-ideal", "ex5", "ex5-ideal")),
                         [](const auto& param) {
                           std::string name =
                               std::get<0>(param.param) + "_" + std::get<1>(param.param);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });
