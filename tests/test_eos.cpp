// EOS conformance: thermodynamic consistency of the sound speed by finite differences,
// c^2 = dp/drho|_e + p/rho^2 dp/de|_rho, inversion e(rho, p), and the paper's reference states.
// The whole consistency check over sampled states (pecm check-eos): tests/test_check_eos.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "framework/catalog/EosModule.hpp"
#include "framework/core/EosConsistency.hpp"
#include "materials/JwlEos.hpp"

#include "materials/IdealGasEos.hpp"
#include "materials/LinearMieGruneisenEos.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

// c^2 = dp/drho|_e + p/rho^2 dp/de|_rho by centred differences (framework/core/EosConsistency).
double consistentC2(const Eos& eos, double rho, double e) {
  return differencedSoundSpeed2(eos, rho, e, 1e-6 * rho, 1e-6 * std::max(1.0, e));
}

void checkConsistent(const Eos& eos, double rho, double e) {
  const double c = eos.soundSpeed(rho, e);
  EXPECT_NEAR(c * c, consistentC2(eos, rho, e), 1e-6 * c * c) << eos.describe();
  const double p = eos.pressure(rho, e);
  EXPECT_NEAR(eos.energyFromPressure(rho, p), e, 1e-9 * std::max(1.0, e));
}

}  // namespace

TEST(Eos, IdealGasIsConsistent) {
  IdealGasEos gas(1.4);
  for (double rho : {0.125, 1.0, 2400.0}) {
    for (double e : {0.5, 2.5, 6.0e6}) checkConsistent(gas, rho, e);
  }
  std::vector<double> rho{1.0, 2.0}, e{2.5, 1.0}, p(2), c(2);
  gas.evaluate(rho, e, p, c);
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], std::sqrt(1.4 * 0.4 * 1.0));
}

TEST(Eos, LinearMieGruneisenConsistentOption) {
  LinearMieGruneisenEos metal(1290.0, 5.0, 15750.0, LinearMieGruneisenEos::SoundSpeed::Consistent);
  for (double rho : {15000.0, 15750.0, 20000.0}) {
    for (double e : {15.87, 1.0e4, 1.0e6}) checkConsistent(metal, rho, e);
  }
  // Table 2's formula c = sqrt(c0^2 + (g - 1)(e + p / rho)) is the consistent one.
  const double p = metal.pressure(17000.0, 2.0e5);
  EXPECT_NEAR(metal.soundSpeed(17000.0, 2.0e5),
              std::sqrt(1290.0 * 1290.0 + 4.0 * (2.0e5 + p / 17000.0)), 1e-9);
}

TEST(Eos, LinearMieGruneisenGammaLawOptionIsNotConsistent) {
  LinearMieGruneisenEos products(6520.0, 3.0, 2470.0, LinearMieGruneisenEos::SoundSpeed::GammaLaw);
  // At the reference state the Table 2 formula gives c0 = sqrt(g (g - 1) e) = 6520 m/s, but the
  // EOS's true sound speed is sqrt(c0^2 + (g - 1)(e + p / rho)) = 9221 m/s.
  EXPECT_NEAR(products.soundSpeed(2470.0, 7.085e6), 6520.0, 0.5);
  EXPECT_NEAR(std::sqrt(consistentC2(products, 2470.0, 7.085e6)), 9221.0, 1.0);
}

TEST(Eos, PaperReferenceStates) {
  IdealGasEos ex1(3.0);
  EXPECT_NEAR(ex1.pressure(2400.0, 6.0e6), 2.88e10, 1.0);
  EXPECT_NEAR(ex1.soundSpeed(2400.0, 6.0e6), 6000.0, 1e-9);
  LinearMieGruneisenEos ex4left(1290.0, 5.0, 15750.0,
                                LinearMieGruneisenEos::SoundSpeed::Consistent);
  EXPECT_NEAR(ex4left.pressure(15750.0, 15.87), 9.998e5, 10.0);  // Table 1 rounds to 1.0e6
  EXPECT_NEAR(ex4left.energyFromPressure(15750.0, 1.0e6), 15.873, 1e-3);
  LinearMieGruneisenEos ex4right(6520.0, 3.0, 2470.0, LinearMieGruneisenEos::SoundSpeed::GammaLaw);
  EXPECT_NEAR(ex4right.pressure(2470.0, 7.085e6), 3.5e10, 1e-4 * 3.5e10);
  LinearMieGruneisenEos ex5right(2520.0, 5.0, 15750.0, LinearMieGruneisenEos::SoundSpeed::GammaLaw);
  EXPECT_NEAR(ex5right.pressure(15750.0, 3.175e5), 2.00025e10, 1e4);
  EXPECT_NEAR(ex5right.soundSpeed(15750.0, 3.175e5), 2520.0, 1.0);
  LinearMieGruneisenEos ex5left(760.0, 1.4, 1.575, LinearMieGruneisenEos::SoundSpeed::Consistent);
  EXPECT_EQ(ex5left.pressure(1.575, 0.0), 0.0);
  EXPECT_NEAR(ex5left.soundSpeed(1.575, 0.0), 760.0, 1e-9);
}

TEST(Eos, NoRealSoundSpeedIsNaN) {
  LinearMieGruneisenEos metal(1290.0, 5.0, 15750.0, LinearMieGruneisenEos::SoundSpeed::Consistent);
  // c^2 = c0^2 (1 + (g - 1)(1 - rho0 / rho)) + g (g - 1) e < 0 for rho < rho0 (g - 1) / g at e = 0.
  EXPECT_TRUE(std::isnan(metal.soundSpeed(0.7 * 15750.0, 0.0)));
  EXPECT_FALSE(std::isnan(metal.soundSpeed(0.9 * 15750.0, 0.0)));
}

// The admissible bound the positivity step limit uses: the sound speed in use vanishes at
// e = minimumEnergy(rho) and is real just above it.
TEST(Eos, MinimumEnergyIsWhereTheSoundSpeedVanishes) {
  IdealGasEos gas(1.4);
  EXPECT_EQ(gas.minimumEnergy(2.0), 0.0);
  for (auto option : {LinearMieGruneisenEos::SoundSpeed::Consistent,
                      LinearMieGruneisenEos::SoundSpeed::GammaLaw}) {
    LinearMieGruneisenEos metal(1290.0, 5.0, 15750.0, option);
    for (double rho : {9000.0, 15750.0, 30000.0}) {
      const double emin = metal.minimumEnergy(rho);
      const double scale = 1290.0 * 1290.0;
      const double c2 = option == LinearMieGruneisenEos::SoundSpeed::Consistent
                            ? metal.consistentSoundSpeed2(rho, emin)
                            : 20.0 * emin;
      EXPECT_NEAR(c2, 0.0, 1e-12 * scale) << rho;
      EXPECT_TRUE(std::isnan(metal.soundSpeed(rho, emin - 1e-6 * scale)));
      EXPECT_GT(metal.soundSpeed(rho, emin + 1e-6 * scale), 0.0);
    }
  }
  // At the reference density the consistent bound is -c0^2 / (gamma (gamma - 1)).
  LinearMieGruneisenEos metal(1290.0, 5.0, 15750.0, LinearMieGruneisenEos::SoundSpeed::Consistent);
  EXPECT_DOUBLE_EQ(metal.minimumEnergy(15750.0), -1290.0 * 1290.0 / 20.0);
}

// The batched bound (one virtual call per block of the state check) is the pointwise one.
TEST(Eos, BatchedMinimumEnergyIsThePointwiseOne) {
  const IdealGasEos gas(1.4);
  const LinearMieGruneisenEos consistent(1290.0, 5.0, 15750.0,
                                         LinearMieGruneisenEos::SoundSpeed::Consistent);
  const LinearMieGruneisenEos gammaLaw(1290.0, 5.0, 15750.0,
                                       LinearMieGruneisenEos::SoundSpeed::GammaLaw);
  const JwlEos jwl({3.712e11, 3.231e9, 4.15, 0.95, 0.30, 1630.0});
  const std::vector<double> rho{0.5, 1.0, 900.0, 1630.0, 9000.0, 15750.0, 30000.0};
  for (const Eos* eos : std::vector<const Eos*>{&gas, &consistent, &gammaLaw, &jwl}) {
    std::vector<double> eMin(rho.size(), 1.0);
    eos->minimumEnergies(rho, eMin);
    for (std::size_t i = 0; i < rho.size(); ++i) {
      EXPECT_EQ(eMin[i], eos->minimumEnergy(rho[i])) << eos->typeName() << " " << rho[i];
    }
  }
}

// The state check runs over chunks of a matter's particles with each chunk's bounds batched:
// of two bad particles in different chunks the first in particle order is named.
TEST(Eos, StateCheckNamesTheFirstBadParticleAcrossChunks) {
  test::SourceScene s("scenes/sod.toml", {"discretization.dx=1e-3"});
  Simulation<1> sim(s.scene, s.catalog);
  const auto& cloud = sim.cloud();
  ASSERT_GT(sim.matters()[0]->end() - sim.matters()[0]->begin(), 800);
  std::vector<double> e(cloud.e(), cloud.e() + cloud.size());
  StageContext<1> stage = test::stateStage(sim, e.data());
  auto named = [&] {
    try {
      checkPhysicalState(stage, sim.matters());
    } catch (const NonPhysicalStateError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(named(), "no error");
  e[700] = -1.0;
  EXPECT_NE(named().find("particle 700 of matter 'left'"), std::string::npos) << named();
  e[300] = -1.0;
  EXPECT_NE(named().find("particle 300 of matter 'left'"), std::string::npos) << named();
  e[300] = e[700] = cloud.e()[0];
  std::vector<double> rho(cloud.rho(), cloud.rho() + cloud.size());
  rho[555] = 0.0;  // a bound at a zero density is not evaluated into the verdict
  stage.rho = rho.data();
  EXPECT_NE(named().find("particle 555 of matter 'left' has a non-positive"), std::string::npos)
      << named();
}
