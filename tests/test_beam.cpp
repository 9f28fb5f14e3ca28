// The ray beam (materials/RayBeam.hpp, physics/beam/BeamDeposition.hpp) in a static slab
// (scenes/multiphysics/beam-slab.toml): at t = 0 the deposited power per volume against
// Beer-Lambert's I0 kappa rho exp(-kappa rho x), the total against I0 (1 - exp(-tau)), the
// attenuation's change at a contact of two coefficients, the same in 2D and 3D rows; and the
// energy budget of a run, E - E_external, which the external-energy account keeps.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/base/Errors.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

constexpr double kI0 = 1.0e8, kRho = 10.0;

// The specific-energy rates of the scene's particles at t = 0, and the external power.
template <int D>
std::pair<std::vector<double>, double> ratesAtStart(Simulation<D>& sim) {
  auto& c = sim.cloud();
  std::vector<double> ydot(c.state.size());
  sim.rhs(0.0, c.state.data(), ydot.data());
  const double* de = c.layout.e(ydot.data());
  return {std::vector<double>(de, de + c.size()), *c.layout.external(ydot.data())};
}

// The uniform slab in D dimensions (front and back with kappa = 0.1: tau = 1 over x in [0, 1]),
// the beam along +x.
template <int D>
void expectBeerLambert(const std::vector<std::string>& overrides) {
  std::vector<std::string> set{"matter.beam.absorption={ front = 0.1, back = 0.1 }"};
  set.insert(set.end(), overrides.begin(), overrides.end());
  SourceScene s("scenes/multiphysics/beam-slab.toml", set);
  Simulation<D> sim(s.scene, s.catalog);
  const auto [de, external] = ratesAtStart(sim);
  const auto& c = sim.cloud();
  const double kappa = 0.1;
  double absorbed = 0.0, area = 1.0;
  for (int a = 1; a < D; ++a) area *= 0.04;  // the cross-section (y, z in [0, 0.04])
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double x = c.x()[D * i];
    const double exact = kI0 * kappa * kRho * std::exp(-kappa * kRho * x);
    // The particle's share is the exact integral over its cell: off the centre's value by
    // (kappa rho dx)^2 / 24 = 4e-6.
    EXPECT_NEAR(kRho * de[i] / exact, 1.0, 1e-5) << "particle " << i << " at x = " << x;
    absorbed += c.m[i] * de[i];
  }
  const double exactTotal = kI0 * area * (1.0 - std::exp(-1.0));
  EXPECT_NEAR(absorbed / exactTotal, 1.0, 1e-12);
  EXPECT_NEAR(external / exactTotal, 1.0, 1e-12);
}

}  // namespace

TEST(RayBeam, UniformSlabDepositsBeerLambertIn1D) {
  expectBeerLambert<1>({});
}

TEST(RayBeam, UniformSlabDepositsBeerLambertAlongRowsIn2DAnd3D) {
  const std::string yz = ", y = [0.0, 0.04]";
  expectBeerLambert<2>({"run.dimension=2", "boundary.y=\"periodic\"",
                        "matter.beam.direction=[1.0, 0.0]", "matter.front.v=[0.0, 0.0]",
                        "matter.back.v=[0.0, 0.0]",
                        "matter.front.region={ x = [0.0, 0.5]" + yz + " }",
                        "matter.back.region={ x = [0.5, 1.0]" + yz + " }"});
  expectBeerLambert<3>({"run.dimension=3", "boundary.y=\"periodic\"", "boundary.z=\"periodic\"",
                        "matter.beam.direction=[1.0, 0.0, 0.0]", "matter.front.v=[0.0, 0.0, 0.0]",
                        "matter.back.v=[0.0, 0.0, 0.0]",
                        "matter.front.region={ x = [0.0, 0.5]" + yz + ", z = [0.0, 0.04] }",
                        "matter.back.region={ x = [0.5, 1.0]" + yz + ", z = [0.0, 0.04] }"});
}

TEST(RayBeam, AttenuationChangesAtTheContactAsTheCoefficientsSay) {
  // front kappa = 0.1, back 0.3: between neighbours the deposition falls by exp(-kappa rho dx).
  SourceScene s("scenes/multiphysics/beam-slab.toml");
  Simulation<1> sim(s.scene, s.catalog);
  const auto [de, external] = ratesAtStart(sim);
  const auto& c = sim.cloud();
  const double dx = 0.01;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const double x0 = c.x()[i], x1 = c.x()[i + 1];
    if (x0 < 0.5 && x1 > 0.5) continue;  // the pair across the contact
    const double kappa = x0 < 0.5 ? 0.1 : 0.3;
    EXPECT_NEAR(std::log(de[i] / de[i + 1]), kappa * kRho * dx, 1e-12) << i;
  }
  // Across the contact: the back's first particle gets the front's transmitted beam.
  const double tauFront = 0.1 * kRho * 0.5;
  EXPECT_NEAR(external / (kI0 * (1.0 - std::exp(-tauFront - 0.3 * kRho * 0.5))), 1.0, 1e-12);
}

TEST(RayBeam, RunKeepsTheEnergyBudgetAndAccountsTheBeam) {
  // To t = 1e-3 the heated front expands; E - E_external changes only by the time integration's
  // error of the kinetic energy (measured -6.9e-9), and the account holds the power times t.
  SourceScene s("scenes/multiphysics/beam-slab.toml");
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_LT(std::abs(r.report.dERel), 1e-7);
  const double power = kI0 * (1.0 - std::exp(-0.5 - 1.5));
  EXPECT_NEAR(r.final.external / (power * 1.0e-3), 1.0, 0.02);
  EXPECT_FALSE(r.report.haveExact);
}

TEST(RayBeam, BadInputNamesTheKey) {
  auto message = [](std::vector<std::string> set) {
    return pecm::test::inputError("scenes/multiphysics/beam-slab.toml", std::move(set));
  };
  EXPECT_NE(message({"matter.beam.absorption={ metal = 0.1 }"}).find("absorption.metal"),
            std::string::npos);
  EXPECT_NE(message({"matter.beam.absorption={ metal = 0.1 }"}).find("valid names: front, back"),
            std::string::npos);
  EXPECT_NE(message({"matter.beam.direction=[0.0]"}).find("nonzero length"), std::string::npos);
  EXPECT_NE(message({"matter.beam.intensity={ t = [0.0, 1.0], value = [1.0] }"})
                .find("as many values as times"),
            std::string::npos);
  EXPECT_NE(message({"matter.beam.intensity=-1.0"}).find("matter.2.intensity"), std::string::npos);
}

// The coupled scene (scenes/multiphysics/beam-ablation.toml, its method pecm): the pulse,
// 1e13 W/m^2 for 1 us with a 0.05 us fall, 1.025e7 J/m^2 in all, crosses the transparent gas
// and the aluminium absorbs 1 - exp(-tau) of it, tau = kappa sigma = 0.37 * 2700 * 0.005 (in 1D
// the column mass sigma does not change as the metal moves). The heated face expands into the
// gas and the metal's front face moves out.
TEST(RayBeam, AblationSceneAbsorbsThePulseAndPushesTheGas) {
  SourceScene s("scenes/multiphysics/beam-ablation.toml");
  Simulation<1> sim(s.scene, s.catalog);
  const double face0 = sim.cloud().x()[sim.matters()[0]->end() - 1];
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  ASSERT_NEAR(r.endTime, 1.0e-5, 1e-15);
  const double fluence = 1.0e13 * (1.0e-6 + 0.5 * 0.05e-6);
  const double absorbed = fluence * (1.0 - std::exp(-0.37 * 2700.0 * 0.005));
  EXPECT_NEAR(r.final.external / absorbed, 1.0, 1e-3);
  const auto* metal = sim.matters()[0];
  double face = -1.0;
  for (Index i = metal->begin(); i < metal->end(); ++i) face = std::max(face, sim.cloud().x()[i]);
  std::printf("absorbed %.6g of %.6g J/m^2; front face %.4g -> %.4g mm\n", r.final.external,
              absorbed, face0 * 1e3, face * 1e3);
  EXPECT_GT(face - face0, 0.1e-3);  // measured 0.27 mm (pecm)
}
