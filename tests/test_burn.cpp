// Program burn with mass transfer (materials/Explosive.hpp, physics/burn/ProgramBurn.hpp) on
// the planar TNT detonation of scenes/multiphysics/detonation-tnt.toml: the transfer itself
// (lit particles change matter, every sum unchanged), the front against D t, the pressure
// behind it against the Chapman-Jouguet pressure of the JWL products, and the budget of a
// symmetric burn, mass, momentum and energy with the chemical energy's account.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/exact/ChapmanJouguet.hpp"
#include "framework/run/Conservation.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

const char* kScene = "scenes/multiphysics/detonation-tnt.toml";
constexpr double kD = 6930.0, kQ = 4.294e6, kRho0 = 1630.0, kH0 = 1.5 * 2.5e-4;

double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

}  // namespace

TEST(ProgramBurn, TransferMovesTheLitParticlesAndKeepsEverySum) {
  SourceScene s(kScene, {"matter.tnt.detonation.speed=6930.0"});
  Simulation<1> sim(s.scene, s.catalog);
  auto& c = sim.cloud();
  const std::size_t n = c.size();
  ASSERT_EQ(sim.matters()[1]->end() - sim.matters()[1]->begin(), 0);  // products start empty
  std::vector<double> x0(n), e0(n);
  for (std::size_t i = 0; i < n; ++i) {
    x0[static_cast<std::size_t>(c.id[i])] = c.x()[i];
    e0[static_cast<std::size_t>(c.id[i])] = c.e()[i];
    c.v()[i] = 1.0e-3 * static_cast<double>(i % 7);  // momentum to carry through
  }
  const io::HistoryRow before = conservationTotals(c, 0.0);
  const double t = 0.5e-5;  // the front at x = D t = 3.465 cm
  const std::vector<Index> moved = sim.transferMatter(t);
  ASSERT_EQ(moved.size(), n);
  const io::HistoryRow after = conservationTotals(c, 0.0);
  EXPECT_LT(relative(after.mass, before.mass), 1e-15);
  EXPECT_LT(relative(after.momentum[0], before.momentum[0]), 1e-14);
  EXPECT_LT(relative(after.total, before.total), 1e-15);
  const auto* tnt = sim.matters()[0];
  const auto* products = sim.matters()[1];
  EXPECT_EQ(tnt->end(), products->begin());
  EXPECT_EQ(products->end(), static_cast<Index>(n));
  std::size_t lit = 0;
  for (std::size_t k = 0; k < n; ++k) lit += x0[k] / kD <= t;
  EXPECT_EQ(static_cast<std::size_t>(products->end() - products->begin()), lit);
  EXPECT_GT(lit, 100u);
  std::vector<bool> seen(n, false);
  for (Index i = 0; i < static_cast<Index>(n); ++i) {
    const auto id = static_cast<std::size_t>(c.id[i]);
    seen[id] = true;
    const bool burnt = x0[id] / kD <= t;
    EXPECT_EQ(c.matter[i], burnt ? products->id() : tnt->id()) << "particle " << id;
    EXPECT_EQ(c.x()[i], x0[id]);  // each particle's state moved with it
    EXPECT_EQ(c.e()[i], e0[id]);
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), static_cast<long>(n));
  EXPECT_TRUE(sim.transferMatter(t).empty());  // nothing more to move at the same time
}

namespace {

// The planar detonation at t_end = 1e-5 s: the front (the furthest particle above half the
// reference pressure), the peak pressure and the particle velocity and density there, and the
// largest |p| ahead of the front (beyond 4 h0).
struct Front {
  double x = -1.0, peak = 0.0, u = 0.0, rho = 0.0, ahead = 0.0, time = 0.0;
};

Front detonate(std::vector<std::string> set, double reference) {
  SourceScene s(kScene, std::move(set));
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  const auto& c = sim.cloud();
  Front f;
  f.time = r.endTime;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.p[i] > 0.5 * reference) f.x = std::max(f.x, c.x()[i]);
    if (c.p[i] > f.peak) {
      f.peak = c.p[i];
      f.u = c.v()[i];
      f.rho = c.rho()[i];
    }
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.x()[i] > f.x + 4.0 * kH0) f.ahead = std::max(f.ahead, std::abs(c.p[i]));
  }
  return f;
}

}  // namespace

// At D = D_CJ (speed = "chapman-jouguet") the state behind the front is the CJ state, where
// the Rayleigh line touches the Hugoniot; the front is smeared over a few h, and the peak
// approaches p_CJ from below as dx falls (measured 9.5 %, 6.8 %, 5.6 %, 4.9 % below at dx =
// 0.25, 0.125, 0.0625, 0.03125 mm: slowly, since at a tangency the state moves as the square
// root of the front's errors; docs/multiphysics.md).
TEST(ProgramBurn, FrontRunsAtDAndThePressureBehindItApproachesChapmanJouguet) {
  SourceScene s(kScene);
  Simulation<1> sim(s.scene, s.catalog);
  const auto cj = chapmanJouguet(sim.matters()[1]->eos(), kRho0, 0.0, kQ);
  EXPECT_NEAR(cj.pressure, 21.0e9, 0.05e9);
  const Front coarse = detonate({}, cj.pressure);
  const Front fine = detonate({"discretization.dx=1.25e-4"}, cj.pressure);
  for (const Front& f : {coarse, fine}) {
    std::printf(
        "front %.6g m (D t = %.6g), peak %.5g GPa (p_CJ %.5g), rho0 D u %.5g GPa, "
        "ahead %.3g Pa\n",
        f.x, cj.detonationSpeed * f.time, f.peak * 1e-9, cj.pressure * 1e-9,
        kRho0 * cj.detonationSpeed * f.u * 1e-9, f.ahead);
    EXPECT_LT(std::abs(f.x - cj.detonationSpeed * f.time), kH0);
    // The peak lies on the Rayleigh line of D, p = rho0 D u: the front is steady at D.
    EXPECT_NEAR(f.peak / (kRho0 * cj.detonationSpeed * f.u), 1.0, 0.01);
    EXPECT_LT(f.ahead, 1e-3 * cj.pressure);  // the unreacted explosive ahead is undisturbed
  }
  EXPECT_NEAR(coarse.peak / cj.pressure, 1.0, 0.11);
  EXPECT_NEAR(fine.peak / cj.pressure, 1.0, 0.08);
  EXPECT_LT(cj.pressure - fine.peak, 0.75 * (cj.pressure - coarse.peak));
}

// Driven faster than D_CJ, the burn is a weak detonation: behind the front the Rayleigh line of
// D cuts the Hugoniot below the CJ point (17.63 GPa at 7000 m/s, 1 % over D_CJ), and the
// plateau behind the front is that state, not CJ's 21 GPa.
TEST(ProgramBurn, FasterThanChapmanJouguetTheBurnIsAWeakDetonation) {
  SourceScene s(kScene);
  Simulation<1> sim(s.scene, s.catalog);
  const auto weak = weakDetonation(sim.matters()[1]->eos(), kRho0, 0.0, kQ, 7000.0);
  EXPECT_NEAR(weak.pressure, 17.63e9, 0.01e9);
  EXPECT_LT(weak.density, chapmanJouguet(sim.matters()[1]->eos(), kRho0, 0.0, kQ).density);
  const Front f = detonate({"matter.tnt.detonation.speed=7000.0"}, weak.pressure);
  std::printf("front %.6g m (D t = %.6g), peak %.5g GPa (weak %.5g)\n", f.x, 7000.0 * f.time,
              f.peak * 1e-9, weak.pressure * 1e-9);
  EXPECT_LT(std::abs(f.x - 7000.0 * f.time), kH0);
  EXPECT_NEAR(f.peak / weak.pressure, 1.0, 0.03);
}

TEST(ProgramBurn, SymmetricBurnConservesMassMomentumAndEnergyWithTheChemicalAccount) {
  // A slab lit at its centre with free faces: the whole slab burns by t = 0.05 / D + tau.
  SourceScene s(kScene, {"matter.tnt.region={ x = [-0.05, 0.05] }", "boundary.x=\"free\"",
                         "run.t_end=8.0e-6", "output.every=8.0e-6"});
  Simulation<1> sim(s.scene, s.catalog);
  double mass = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) mass += sim.cloud().m[i];
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_EQ(sim.matters()[0]->end() - sim.matters()[0]->begin(), 0);  // all burnt
  EXPECT_EQ(r.final.mass, r.initial.mass);
  EXPECT_LT(std::abs(r.report.dPRel), 1e-12);
  EXPECT_LT(std::abs(r.report.dERel), 1e-3);
  std::printf("chemical energy released %.9g of q M; dE_rel %.3g, dP_rel %.3g\n",
              r.final.external / (kQ * mass), r.report.dERel, r.report.dPRel);
  EXPECT_NEAR(r.final.external / (kQ * mass), 1.0, 1e-3);
}

TEST(ProgramBurn, BadInputNamesTheKey) {
  auto message = [](std::vector<std::string> set) {
    return pecm::test::inputError(kScene, std::move(set));
  };
  const std::string unknown = message({"matter.tnt.detonation.products=\"gas\""});
  EXPECT_NE(unknown.find("matter.0.detonation.products"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("valid names: tnt-products"), std::string::npos) << unknown;
  EXPECT_NE(message({"matter.tnt.detonation.products=\"tnt\""}).find("the explosive itself"),
            std::string::npos);
  EXPECT_NE(message({"matter.tnt.detonation.speed=0.0"}).find("detonation.speed"),
            std::string::npos);
  const std::string state = message({"matter.tnt-products.e=1.0"});
  EXPECT_NE(state.find("matter.1.e"), std::string::npos) << state;
  EXPECT_NE(state.find("without region"), std::string::npos) << state;
}

TEST(ProgramBurn, ListShowsTheMultiphysicsEntries) {
  // The built-in entries, and the module plugin's with the file it came from.
  const auto r = pecm::test::runPecm("list --plugin " + std::string(PECM_TEST_BINARY_DIR) +
                                     "/lib/libpecm_body_force.so");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* name : {"explosive", "program-burn", "jwl", "ray-beam", "beam-deposition",
                           "heat-conduction", "body-force", "libpecm_body_force.so"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << " in\n" << r.output;
  }
}

// The coupled scene (scenes/multiphysics/explosive-plate.toml, its method pecm): the charge
// burns out and drives the plate; at t_end the plate's speed is near Gurney's open-faced
// sandwich estimate, sqrt(2 E_G) [((1 + 2 M/C)^3 + 1) / (6 (1 + M/C)) + M/C]^(-1/2) = 835 m/s
// with TNT's sqrt(2 E_G) = 2440 m/s (measured: pecm 712, sph 755, crksph 763 m/s; Gurney's
// estimate is good to about 10 %).
TEST(ProgramBurn, ExplosivePlateBurnsOutAndDrivesThePlateNearGurney) {
  SourceScene s("scenes/multiphysics/explosive-plate.toml");
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  ASSERT_NEAR(r.endTime, 3.0e-5, 1e-15);
  EXPECT_EQ(sim.matters()[0]->end() - sim.matters()[0]->begin(), 0);  // all burnt
  const auto* metal = sim.matters()[2];
  double mass = 0.0, momentum = 0.0;
  for (Index i = metal->begin(); i < metal->end(); ++i) {
    mass += sim.cloud().m[i];
    momentum += sim.cloud().m[i] * sim.cloud().v()[i];
  }
  const double ratio = (15750.0 * 0.01) / (1630.0 * 0.05);
  const double gurney =
      2440.0 / std::sqrt((std::pow(1.0 + 2.0 * ratio, 3) + 1.0) / (6.0 * (1.0 + ratio)) + ratio);
  EXPECT_NEAR(gurney, 835.0, 1.0);
  std::printf("plate speed %.1f m/s, Gurney %.1f m/s\n", momentum / mass, gurney);
  EXPECT_NEAR(momentum / mass / gurney, 1.0, 0.2);
}
