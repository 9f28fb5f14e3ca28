// The metal EOS (materials/MieGruneisenEos.hpp, docs/solids.md): the shock Mie-Grueneisen form
// holds its own Us-up Hugoniot (every Rankine-Hugoniot state to round-off), passes the whole
// consistency check across both branches, joins them with the same value and slope at rho0,
// stops at the Hugoniot's pole, and names bad parameters. Tillotson (materials/TillotsonEos.hpp)
// gives its branches' pressures (values computed apart from the code), is continuous across
// its vaporization energies and passes the consistency check, cold expanded states included.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/core/EosConsistency.hpp"
#include "materials/MieGruneisenEos.hpp"
#include "materials/TillotsonEos.hpp"
#include "tests/PecmCommand.hpp"

using namespace pecm;

namespace {

// Aluminium 2024 and copper (Steinberg 1996).
const MieGruneisenEos kAluminium(2785.0, 5328.0, 1.338, 2.0);
const MieGruneisenEos kCopper(8930.0, 3940.0, 1.489, 2.02);

}  // namespace

TEST(MieGruneisen, HoldsItsHugoniotToRoundOff) {
  // Behind a shock of particle speed up: rho = rho0 Us / (Us - up), p = rho0 Us up,
  // e = up^2 / 2 (mass, momentum and energy across the front from rest at p = 0, e = 0).
  for (const MieGruneisenEos* eos : {&kAluminium, &kCopper}) {
    for (double up : {10.0, 250.0, 1000.0, 2000.0, 4000.0}) {
      const auto h = eos->hugoniot(up);
      EXPECT_NEAR(eos->pressure(h.rho, h.e), h.p, 1e-13 * h.p) << eos->describe() << " up " << up;
      // The inversion divides the thermal part out of p: its round-off is that of p over
      // dp/de = Gamma0 rho0 (at up = 10 m/s p is 535 times the thermal pressure).
      const double scale = h.p / eos->pressureDerivatives(h.rho, h.e).dE;
      EXPECT_NEAR(eos->energyFromPressure(h.rho, h.p), h.e, 1e-13 * scale) << up;
    }
  }
  // Aluminium at up = 1000 m/s: Us = 6666 m/s, p = 18.565 GPa (the shock tables' 18.6 GPa).
  const auto h = kAluminium.hugoniot(1000.0);
  EXPECT_DOUBLE_EQ(h.us, 6666.0);
  EXPECT_NEAR(h.p, 1.8565e10, 1e6);
}

TEST(MieGruneisen, PassesTheConsistencyCheckOnBothBranches) {
  for (const MieGruneisenEos* eos : {&kAluminium, &kCopper}) {
    // Samples over [0.5, 2] rho0: expansion and compression, energies about the bound.
    const std::vector<double> rho{eos->referenceDensity()}, e{1.0e5};
    const auto report = checkEosConsistency(*eos, sampleAround(*eos, rho, e));
    EXPECT_TRUE(report.passed()) << eos->describe() << ": " << report.failedChecks();
    for (const auto& c : report.checks) EXPECT_GT(c.states, 0u) << c.name;
  }
}

TEST(MieGruneisen, TheBranchesMeetWithOneValueAndSlope) {
  const double rho0 = kAluminium.referenceDensity(), e = 3.0e5, d = 1e-7 * rho0;
  const double below = kAluminium.pressure(rho0 - d, e), above = kAluminium.pressure(rho0 + d, e);
  const double at = kAluminium.pressure(rho0, e);
  EXPECT_DOUBLE_EQ(at, 2.0 * rho0 * e);  // Gamma0 rho0 e: no compression term at rho0
  // Both one-sided slopes are c0^2 (to the first order in d).
  EXPECT_NEAR((above - at) / d, 5328.0 * 5328.0, 1e-5 * 5328.0 * 5328.0);
  EXPECT_NEAR((at - below) / d, 5328.0 * 5328.0, 1e-9 * 5328.0 * 5328.0);
  EXPECT_DOUBLE_EQ(kAluminium.pressureDerivatives(rho0 - d, e).dRho, 5328.0 * 5328.0);
  EXPECT_NEAR(kAluminium.pressureDerivatives(rho0 + d, e).dRho, 5328.0 * 5328.0,
              1e-5 * 5328.0 * 5328.0);
  // At rho0, e = 0: the bulk sound speed.
  EXPECT_NEAR(kAluminium.soundSpeed(rho0, 0.0), 5328.0, 1e-9);
}

TEST(MieGruneisen, StopsAtTheHugoniotsPole) {
  // eta = 1/s: rho = rho0 s / (s - 1) = 11,024.9 kg/m^3 for aluminium.
  const double pole = 2785.0 * 1.338 / 0.338;
  EXPECT_TRUE(std::isfinite(kAluminium.pressure(0.999 * pole, 0.0)));
  EXPECT_GT(kAluminium.pressure(0.999 * pole, 0.0), 1e13);
  EXPECT_TRUE(std::isnan(kAluminium.pressure(pole, 0.0)));
  EXPECT_TRUE(std::isnan(kAluminium.soundSpeed(1.01 * pole, 0.0)));
  // Without a pole (s <= 1) every compression is finite.
  const MieGruneisenEos soft(2785.0, 5328.0, 1.0, 2.0);
  EXPECT_TRUE(std::isfinite(soft.pressure(100.0 * 2785.0, 0.0)));
}

TEST(MieGruneisen, BadParametersNameTheKey) {
  const std::string scene = std::string(PECM_SOURCE_DIR) + "/scenes/paper/ex4.toml";
  auto check = [&](const std::string& eos) {
    return test::runPecm("check " + scene + " --set 'matter.0.eos=" + eos + "'");
  };
  const auto good = check("{ type = \"mie-gruneisen\", c0 = 3940.0, s = 1.489, gamma0 = 2.02 }");
  EXPECT_EQ(good.code, 0) << good.output;
  const auto negative = check("{ type = \"mie-gruneisen\", c0 = -1.0, s = 1.489, gamma0 = 2.02 }");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.output.find("c0: must be > 0"), std::string::npos) << negative.output;
  const auto noSlope = check("{ type = \"mie-gruneisen\", c0 = 3940.0, gamma0 = 2.02 }");
  EXPECT_EQ(noSlope.code, 2);
  EXPECT_NE(noSlope.output.find("eos.s"), std::string::npos) << noSlope.output;
  const auto gamma = check("{ type = \"mie-gruneisen\", c0 = 3940.0, s = 1.489, gamma0 = -2.0 }");
  EXPECT_EQ(gamma.code, 2);
  EXPECT_NE(gamma.output.find("gamma0: must be >= 0"), std::string::npos) << gamma.output;
}

TEST(MieGruneisen, AMetalOfItRunsAgainstTheExactRiemannSolution) {
  // The paper's ex4 with its metal as a tungsten-like Mie-Grueneisen solid (c0 = 4030 m/s,
  // s = 1.23, Gamma0 = 1.54): the exact solver takes the EOS's Hugoniot and isentrope, and the
  // run (pecm, dx = 2 mm) ends with its error against them. Measured: L1_rho = 13.3 kg/m^3
  // (8e-4 of the metal's density), dE_rel = 3.5e-5.
  const auto r = test::runPecm(
      "run " + std::string(PECM_SOURCE_DIR) +
      "/scenes/paper/ex4.toml --quiet --set discretization.dx=2e-3 --set 'matter.0.eos={ type = "
      "\"mie-gruneisen\", c0 = 4030.0, s = 1.23, gamma0 = 1.54 }' --out " +
      std::string(PECM_TEST_BINARY_DIR) + "/metal-eos-ex4");
  ASSERT_EQ(r.code, 0) << r.output;
  auto value = [&](const std::string& key) {
    const auto at = r.output.find(" " + key + "=");
    EXPECT_NE(at, std::string::npos) << key << " in " << r.output;
    return at == std::string::npos ? 1e300 : std::stod(r.output.substr(at + key.size() + 2));
  };
  EXPECT_LT(value("L1_rho"), 20.0);
  EXPECT_LT(std::abs(value("dE_rel")), 1e-4);
}

namespace {

// Granite (Benz & Asphaug 1999).
const TillotsonEos kGranite({2680.0, 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5.0, 5.0});

}  // namespace

TEST(Tillotson, GivesEachBranchsPressure) {
  const double rho0 = 2680.0;
  struct Row {
    double rho, e, p;
  };
  for (const Row& r : {Row{rho0, 0.0, 0.0},                           // the reference
                       Row{1.2 * rho0, 1.0e6, 9934889850.249584},     // compressed
                       Row{0.8 * rho0, 1.0e6, 731228469.7508904},     // expanded, cold
                       Row{0.8 * rho0, 1.0e7, 21197489496.99025},     // in between
                       Row{0.8 * rho0, 2.0e7, 34495576909.32537},     // expanded, hot
                       Row{2.0 * rho0, 5.0e7, 365592982456.1404}}) {  // strong compression
    EXPECT_NEAR(kGranite.pressure(r.rho, r.e), r.p, 1e-13 * std::abs(r.p) + 1e-6)
        << r.rho << " " << r.e;
  }
  // At rho0 and e = 0 the sound speed is sqrt(A / rho0).
  EXPECT_NEAR(kGranite.soundSpeed(rho0, 0.0), std::sqrt(1.8e10 / rho0), 1e-9);
}

TEST(Tillotson, IsContinuousAcrossTheVaporizationEnergies) {
  for (double rho : {0.5 * 2680.0, 0.8 * 2680.0, 0.95 * 2680.0}) {
    for (double e : {3.5e6, 1.8e7}) {
      const double below = kGranite.pressure(rho, e * (1.0 - 1e-12));
      const double above = kGranite.pressure(rho, e * (1.0 + 1e-12));
      EXPECT_NEAR(below, above, 1e-9 * std::abs(above)) << rho << " " << e;
    }
  }
}

TEST(Tillotson, PassesTheConsistencyCheck) {
  // Around a compressed hot state and a cold one: samples over [0.5, 2] rho0 reach the cold
  // expanded states without a real sound speed, whose bound minimumEnergy gives.
  for (double e0 : {1.0e5, 5.0e6}) {
    const std::vector<double> rho{2680.0}, e{e0};
    const auto report = checkEosConsistency(kGranite, sampleAround(kGranite, rho, e));
    EXPECT_TRUE(report.passed()) << e0 << ": " << report.failedChecks();
    for (const auto& c : report.checks) EXPECT_GT(c.states, 0u) << c.name;
  }
  // Granite at half its density has no real sound speed below 1.1087 MJ/kg.
  EXPECT_TRUE(std::isnan(kGranite.soundSpeed(0.5 * 2680.0, 0.0)));
  EXPECT_NEAR(kGranite.minimumEnergy(0.5 * 2680.0), 1108744.111344561, 1e-3);
  // The form's pole w = 0 (e = -E0 eta^2): no state.
  EXPECT_TRUE(std::isnan(kGranite.soundSpeed(2680.0, -1.6e7)));
}

TEST(Tillotson, BadParametersNameTheKey) {
  const std::string scene = std::string(PECM_SOURCE_DIR) + "/scenes/paper/ex4.toml";
  const std::string granite =
      "type = \"tillotson\", a = 0.5, b = 1.3, A = 1.8e10, B = 1.8e10, "
      "E0 = 1.6e7, alpha = 5.0, beta = 5.0, E_iv = 3.5e6";
  const auto good =
      test::runPecm("check " + scene + " --set 'matter.0.eos={ " + granite + ", E_cv = 1.8e7 }'");
  EXPECT_EQ(good.code, 0) << good.output;
  const auto bad =
      test::runPecm("check " + scene + " --set 'matter.0.eos={ " + granite + ", E_cv = 1.0e6 }'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("E_cv: must exceed E_iv"), std::string::npos) << bad.output;
}
