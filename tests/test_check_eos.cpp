// The EOS consistency checker (framework/core/EosConsistency.hpp) and `pecm check-eos`: the
// built-in EOS and the stiffened-gas plugin pass; an EOS broken in one way at a time fails
// exactly the check that measures it; the command exits 0, 3 naming the matter and the check
// (the paper's ex4 products, whose Table 2 sound speed is not the consistent one), or 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "framework/core/EosConsistency.hpp"
#include "materials/IdealGasEos.hpp"
#include "materials/JwlEos.hpp"
#include "materials/LinearMieGruneisenEos.hpp"
#include "tests/PecmCommand.hpp"

using namespace pecm;

namespace {

// A stiffened gas, p = (gamma - 1) rho e - gamma p_inf, with one defect switched on at a time.
struct Defects {
  double soundSpeedFactor = 1.0;  // soundSpeed times this
  double inverseError = 0.0;      // energyFromPressure off by this fraction
  bool realEverywhere = false;    // soundSpeed sqrt(|c^2|): never NaN
  double minimumShift = 0.0;      // minimumEnergy off by this fraction
};

class TestStiffenedGas final : public Eos {
 public:
  explicit TestStiffenedGas(Defects d = {}) : d_(d) {}
  std::string typeName() const override { return "test-stiffened-gas"; }
  std::string describe() const override { return typeName(); }
  double pressure(double rho, double e) const override { return (g_ - 1.0) * rho * e - g_ * pInf_; }
  double soundSpeed(double rho, double e) const override {
    const double c2 = g_ * (pressure(rho, e) + pInf_) / rho;
    if (d_.realEverywhere) return d_.soundSpeedFactor * std::sqrt(std::abs(c2));
    return c2 >= 0.0 ? d_.soundSpeedFactor * std::sqrt(c2)
                     : std::numeric_limits<double>::quiet_NaN();
  }
  Derivatives pressureDerivatives(double rho, double e) const override {
    return {(g_ - 1.0) * e, (g_ - 1.0) * rho};
  }
  double energyFromPressure(double rho, double p) const override {
    return (1.0 + d_.inverseError) * (p + g_ * pInf_) / ((g_ - 1.0) * rho);
  }
  double minimumEnergy(double rho) const override { return (1.0 + d_.minimumShift) * pInf_ / rho; }

 private:
  Defects d_;
  double g_ = 4.4, pInf_ = 6.0e8;
};

// The checks of a report that failed, as checkEosConsistency names them.
std::string failedAround(const Eos& eos, double rho, double e) {
  const std::vector<double> r{rho, 1.1 * rho}, en{e, 1.2 * e};
  return checkEosConsistency(eos, sampleAround(eos, r, en)).failedChecks();
}

// A scene file in a directory of its own, removed with it.
struct SceneFile {
  explicit SceneFile(const std::string& text)
      : dir(std::filesystem::temp_directory_path() /
            ("pecm_check_eos_" + std::to_string(getpid()) + "_" + std::to_string(counter++))) {
    std::filesystem::create_directories(dir);
    std::ofstream(path()) << text;
  }
  ~SceneFile() { std::filesystem::remove_all(dir); }
  std::string path() const { return (dir / "scene.toml").string(); }
  std::filesystem::path dir;
  static inline int counter = 0;
};

const char* kWater = R"(
[run]
t_end = 1.0e-6
[discretization]
dx = 0.01
[[matter]]
name = "water"
class = "fluid"
region = { x = [0.0, 0.5] }
rho = 1000.0
p = 1.0e9
eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
[[matter]]
name = "cold-water"
class = "fluid"
region = { x = [0.5, 1.0] }
rho = 1000.0
p = 1.0e5
eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
)";

std::string stiffenedGasPlugin() {
  return std::string(PECM_TEST_BINARY_DIR) + "/lib/libpecm_stiffened_gas.so";
}

}  // namespace

TEST(CheckEos, DifferencedSoundSpeedIsTheIdealGasOne) {
  const IdealGasEos gas(1.4);
  EXPECT_NEAR(differencedSoundSpeed2(gas, 1.0, 2.5, 1e-6, 2.5e-6), 1.4 * 0.4 * 2.5, 1e-8);
}

TEST(CheckEos, SamplingSpansTheInitialStatesAndTheBound) {
  const TestStiffenedGas water;
  const std::vector<double> rho{1000.0, 1200.0}, e{7.765e5, 8.0e5};
  const EosSampling s = sampleAround(water, rho, e);
  ASSERT_EQ(s.densities.size(), 9u);
  EXPECT_DOUBLE_EQ(s.densities.front(), 500.0);
  EXPECT_NEAR(s.densities.back(), 2400.0, 1e-9);
  EXPECT_EQ(s.states(), 81u);
  // s: the largest e - e_min(rho) of the initial states (e_min = p_inf / rho: 1.765e5, 3e5).
  EXPECT_NEAR(s.energyScale, 3.0e5, 1e-6);
  for (std::size_t k = 0; k < s.densities.size(); ++k) {
    const double eMin = water.minimumEnergy(s.densities[k]);
    EXPECT_LT(s.energies[k].front(), eMin);  // states without a real sound speed
    EXPECT_GT(s.energies[k].back(), eMin + 9.0 * s.energyScale);
  }
}

TEST(CheckEos, TheBuiltInEquationsOfStatePass) {
  EXPECT_EQ(failedAround(TestStiffenedGas(), 1000.0, 7.765e5), "");
  EXPECT_EQ(failedAround(IdealGasEos(1.4), 1.0, 2.5), "");
  EXPECT_EQ(failedAround(LinearMieGruneisenEos(1290.0, 5.0, 15750.0,
                                               LinearMieGruneisenEos::SoundSpeed::Consistent),
                         15750.0, 15.87),
            "");
  EXPECT_EQ(failedAround(JwlEos({3.712e11, 3.231e9, 4.15, 0.95, 0.30, 1630.0}), 1630.0, 4.0e6), "");
  // gamma = 1: p does not depend on e (no inversion), c^2 = c0^2 everywhere.
  const LinearMieGruneisenEos solid(1290.0, 1.0, 15750.0,
                                    LinearMieGruneisenEos::SoundSpeed::Consistent);
  const std::vector<double> rho{15750.0}, e{1.0e3};
  const auto report = checkEosConsistency(solid, sampleAround(solid, rho, e));
  EXPECT_TRUE(report.passed()) << report.failedChecks();
  EXPECT_EQ(report.checks[2].name, "inverse");
  EXPECT_EQ(report.checks[2].states, 0u);
}

TEST(CheckEos, EachDefectFailsItsCheck) {
  const double rho = 1000.0, e = 7.765e5;
  EXPECT_EQ(failedAround(TestStiffenedGas({.soundSpeedFactor = 1.1}), rho, e),
            "c2-derivatives, c2-difference");
  EXPECT_EQ(failedAround(TestStiffenedGas({.soundSpeedFactor = 1.0 + 1e-5}), rho, e),
            "c2-derivatives, c2-difference");
  EXPECT_EQ(failedAround(TestStiffenedGas({.inverseError = 1e-7}), rho, e), "inverse");
  EXPECT_EQ(failedAround(TestStiffenedGas({.realEverywhere = true}), rho, e),
            "nan, minimum-energy");
  EXPECT_EQ(failedAround(TestStiffenedGas({.minimumShift = 1e-3}), rho, e), "minimum-energy");
  EXPECT_EQ(failedAround(TestStiffenedGas({.minimumShift = -1e-3}), rho, e), "minimum-energy");
  // The Table 2 formula c^2 = gamma (gamma - 1) e for ex4's products is not the consistent one.
  EXPECT_EQ(failedAround(LinearMieGruneisenEos(6520.0, 3.0, 2470.0,
                                               LinearMieGruneisenEos::SoundSpeed::GammaLaw),
                         2470.0, 7.085e6),
            "c2-derivatives, c2-difference, nan");
}

TEST(CheckEos, StiffenedGasPluginPasses) {
  const SceneFile scene(kWater);
  const auto r = test::runPecm("check-eos " + scene.path() + " --plugin " + stiffenedGasPlugin() +
                               " --set matter.1.p=2.0e5");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("matter 'water' (fluid): stiffened-gas gamma=4.4"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("matter 'cold-water'"), std::string::npos) << r.output;
  for (const char* check :
       {"c2-derivatives", "c2-difference", "inverse", "nan", "minimum-energy"}) {
    EXPECT_NE(r.output.find(check), std::string::npos) << check;
  }
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("every check of 2 matter(s) passes"), std::string::npos) << r.output;
}

TEST(CheckEos, InconsistentSoundSpeedExitsThreeNamingMatterAndCheck) {
  const auto r =
      test::runPecm("check-eos " + std::string(PECM_SOURCE_DIR) + "/scenes/paper/ex4.toml");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("check-eos: FAILED matter 'products' (linear-mie-gruneisen): "
                          "c2-derivatives, c2-difference, nan"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("FAILED matter 'metal'"), std::string::npos) << r.output;
}

TEST(CheckEos, BadInputExitsTwo) {
  EXPECT_EQ(test::runPecm("check-eos no_such_scene.toml").code, 2);
  const SceneFile scene(kWater);
  // The scene's EOS type is a plugin's that is not loaded.
  const auto r = test::runPecm("check-eos " + scene.path());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("stiffened-gas"), std::string::npos) << r.output;
  EXPECT_EQ(test::runPecm("check-eos " + scene.path() + " --plugin no_such_plugin").code, 2);
  EXPECT_EQ(test::runPecm("check-eos " + scene.path() + " --method sph").code, 2);
}
