// Regression of the paper's examples 1 and 4 at dx = 2 mm for SPH, the PECM readings and
// CRKSPH: L1 rho, gap_max and overheat against the values recorded when docs/verification.md was
// generated, to 2 % (a change that moves a method's result must be recorded on purpose). Also:
// the exact solution is unaffected by the domain ends over the compared window (doubling the
// buffer width changes nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

struct Recorded {
  const char* scene;
  const char* method;
  double l1Rho;     // kg/m^3
  double gapMax;    // interface gap / initial spacing
  double overheat;  // relative centre overheating (ex1); NaN for ex4
};

RunSummary runPaper(const std::string& scene, const std::string& method,
                    std::vector<std::string> extra = {}) {
  std::vector<std::string> set = {"discretization.dx=2e-3", "run.method=\"" + method + "\""};
  set.insert(set.end(), extra.begin(), extra.end());
  return test::runWithoutOutput("scenes/paper/" + scene + ".toml", set);
}

class PaperRegression : public ::testing::TestWithParam<Recorded> {};

}  // namespace

TEST_P(PaperRegression, MatchesTheRecordedErrors) {
  const Recorded& r = GetParam();
  const RunSummary s = runPaper(r.scene, r.method);
  const ErrorReport& e = s.report;
  ASSERT_NEAR(s.endTime, 5e-5, 1e-12);
  EXPECT_NEAR(e.errors.l1[0], r.l1Rho, 0.02 * r.l1Rho);
  EXPECT_NEAR(e.gapMax, r.gapMax, 0.02 * r.gapMax);
  if (std::isnan(r.overheat)) {
    EXPECT_TRUE(std::isnan(e.overheat));
  } else {
    EXPECT_NEAR(e.overheat, r.overheat, 0.02 * r.overheat);
  }
}

// Recorded with `pecm compare scenes/paper/exN.toml --methods
// sph,pecm,pecm-literal,pecm-consistent, crksph
// --set discretization.dx=2e-3`.
INSTANTIATE_TEST_SUITE_P(
    Examples, PaperRegression,
    ::testing::Values(Recorded{"ex1", "sph", 12.80644, 1.126892, 5.045876e-02},
                      Recorded{"ex1", "pecm", 5.6162, 1.0, 9.4572e-02},
                      Recorded{"ex1", "pecm-literal", 25.59744, 1.171097, 9.120303e-02},
                      Recorded{"ex1", "pecm-consistent", 136.5439, 82.93361, 4.451125e-01},
                      Recorded{"ex1", "crksph", 9.530987, 1.0, 9.845965e-03},
                      Recorded{"ex4", "sph", 48.71893, 1.610603, NAN},
                      Recorded{"ex4", "pecm", 46.238, 1.0, NAN},
                      Recorded{"ex4", "pecm-literal", 62.90792, 1.020223, NAN},
                      Recorded{"ex4", "pecm-consistent", 59.40606, 1.039609, NAN},
                      Recorded{"ex4", "crksph", 53.58657, 1.0, NAN}),
    [](const ::testing::TestParamInfo<Recorded>& p) {
      std::string name = std::string(p.param.scene) + "_" + p.param.method;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

// The buffers keep the domain ends' waves out of [-1, 1] until t_end: twice the buffer width
// gives the same errors to 1e-7 (measured 2e-9: the particle order of the longer cloud changes
// the summation order).
TEST(PaperRegression, BufferWidthDoesNotChangeTheErrors) {
  const RunSummary a = runPaper("ex4", "sph");
  const RunSummary b = runPaper("ex4", "sph", {"boundary.buffer_safety=2.5"});
  EXPECT_GT(b.particles, a.particles);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.report.errors.l1[k], b.report.errors.l1[k], 1e-7 * a.report.errors.l1[k]);
  }
}
