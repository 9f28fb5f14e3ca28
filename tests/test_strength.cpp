// Strength of solids (docs/solids.md): the radial return puts a state beyond the yield stress
// onto the von Mises surface and counts the plastic strain; the Jaumann rate leaves the norm of
// S unchanged under a rigid rotation (over a full turn) and keeps S traceless; the strength
// models give their yield stresses and moduli at tabulated states (values computed apart from
// the code, from the papers' formulas); bad parameters and unknown models name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "framework/base/Errors.hpp"
#include "framework/catalog/Catalog.hpp"
#include "framework/scene/SceneNode.hpp"
#include "materials/JohnsonCookStrength.hpp"
#include "materials/SteinbergGuinanStrength.hpp"
#include "physics/solids/DeviatoricStress.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using solids::Tensor;

namespace {

// A random traceless symmetric deviator of size `scale` (in 1D and 2D the in-plane part).
template <int D>
Tensor<D> randomDeviator(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Tensor<D> s;
  for (int a = 0; a < D; ++a) {
    for (int b = a; b < D; ++b) s(a, b) = s(b, a) = scale * u(rng);
  }
  if constexpr (D == 3) s -= (s.trace() / 3.0) * Tensor<D>::Identity();
  return s;
}

template <int D>
void checkRadialReturn() {
  std::mt19937 rng(7 + D);
  const double g = 4.6e10, y = 2.9e8;
  for (int k = 0; k < 200; ++k) {
    Tensor<D> s = randomDeviator<D>(rng, 1.0e9);
    const Tensor<D> before = s;
    const double sigma = solids::equivalentStress<D>(s);
    const double dEps = solids::radialReturn<D>(s, y, g);
    if (sigma > y) {
      EXPECT_NEAR(solids::equivalentStress<D>(s), y, 1e-12 * y) << "D = " << D;
      EXPECT_NEAR(dEps, (sigma - y) / (3.0 * g), 1e-15);
      EXPECT_LT((s - (y / sigma) * before).norm(), 1e-12 * s.norm());  // radial: same direction
    } else {
      EXPECT_EQ(dEps, 0.0);
      EXPECT_EQ(s, before);
    }
  }
}

// y' = f(y) by classical RK4.
template <class T, class F>
T rk4(const T& y, double dt, F f) {
  const T k1 = f(y), k2 = f(y + 0.5 * dt * k1), k3 = f(y + 0.5 * dt * k2), k4 = f(y + dt * k3);
  return y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <int D>
void checkRotation(const Tensor<D>& spin) {
  std::mt19937 rng(11);
  const Tensor<D> s0 = randomDeviator<D>(rng, 1.0e8);
  // The rate is orthogonal to S at every state: S : (W S - S W) = 0.
  const Tensor<D> rate = solids::jaumannRate<D>(s0, spin, 4.6e10);
  EXPECT_LT(std::abs((s0.array() * rate.array()).sum()), 1e-15 * s0.norm() * rate.norm());
  // A full turn of the rigid rotation at 1000 rad/s, 2000 RK4 steps.
  const double omega = 1000.0, turn = 2.0 * M_PI / omega;
  const int steps = 2000;
  Tensor<D> s = s0;
  for (int k = 0; k < steps; ++k) {
    s = rk4(s, turn / steps,
            [&](const Tensor<D>& x) { return solids::jaumannRate<D>(x, spin, 4.6e10); });
  }
  EXPECT_NEAR(s.norm(), s0.norm(), 1e-12 * s0.norm());
  EXPECT_LT((s - s0).norm(), 1e-9 * s0.norm());  // the turn brings S back
  if constexpr (D == 3) {
    EXPECT_LT(std::abs(s.trace()), 1e-12 * s0.norm());
  }
}

double jcYield(const JohnsonCookStrength& jc, double eps, double rate, double t) {
  StrengthState s;
  s.plasticStrain = eps;
  s.strainRate = rate;
  s.e = (t - 298.0) * 383.0;
  return jc.yieldStress(s);
}

StrengthState sgState(double eps, double p, double eta, double t) {
  StrengthState s;
  s.plasticStrain = eps;
  s.p = p;
  s.rho = eta * 8930.0;
  s.e = (t - 300.0) * 383.0;
  return s;
}

}  // namespace

TEST(Strength, RadialReturnPutsTheStateOnTheYieldSurface) {
  checkRadialReturn<1>();
  checkRadialReturn<2>();
  checkRadialReturn<3>();
  // 1D: the uniaxial deviator at yield is 2/3 Y (sqrt(3 J2) = 3/2 |S_xx|).
  Tensor<1> s;
  s << 1.0e9;
  solids::radialReturn<1>(s, 3.0e8, 4.6e10);
  EXPECT_NEAR(s(0, 0), 2.0e8, 1e-6);
  // Y = 0: no deviatoric stress (a fluid, a melted solid).
  Tensor<2> t = Tensor<2>::Constant(1.0e7);
  solids::radialReturn<2>(t, 0.0, 4.6e10);
  EXPECT_EQ(t.norm(), 0.0);
}

TEST(Strength, JaumannRateIsObjectiveOverAFullTurn) {
  Tensor<2> w2;
  w2 << 0.0, -1000.0, 1000.0, 0.0;
  checkRotation<2>(w2);
  Tensor<3> w3;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;  // unit
  w3 << 0.0, -axis.z(), axis.y(), axis.z(), 0.0, -axis.x(), -axis.y(), axis.x(), 0.0;
  checkRotation<3>(Tensor<3>(1000.0 * w3));
}

TEST(Strength, JaumannRateOfUniaxialStrainIsFourThirdsG) {
  Tensor<1> s = Tensor<1>::Zero(), l;
  l << 2.0e3;  // dv/dx
  EXPECT_DOUBLE_EQ(solids::jaumannRate<1>(s, l, 3.0e10)(0, 0), 4.0 / 3.0 * 3.0e10 * 2.0e3);
  // A pure expansion in 3D has no deviatoric rate.
  const Tensor<3> expansion = 5.0 * Tensor<3>::Identity();
  EXPECT_LT(solids::jaumannRate<3>(Tensor<3>::Zero(), expansion, 3.0e10).norm(), 1e-3);
}

TEST(Strength, JohnsonCookAtTabulatedStates) {
  // OFHC copper, Johnson & Cook 1983.
  const JohnsonCookStrength jc({4.6e10, 9.0e7, 2.92e8, 0.31, 0.025, 1.09, 1356.0, 383.0});
  EXPECT_NEAR(jcYield(jc, 0.0, 1.0, 298.0), 9.0e7, 1e-6);
  EXPECT_NEAR(jcYield(jc, 0.1, 1.0e3, 298.0), 273255751.87598604, 1e-4);
  EXPECT_NEAR(jcYield(jc, 0.5, 1.0e4, 600.0), 298375889.8971438, 1e-4);
  // Below the reference rate: the quasi-static factor 1, not a softening logarithm.
  EXPECT_NEAR(jcYield(jc, 1.0, 0.01, 1000.0), 137723641.42944086, 1e-4);
  EXPECT_EQ(jcYield(jc, 0.2, 1.0, 1356.0), 0.0);  // melted
  EXPECT_EQ(jc.shearModulus({}), 4.6e10);
}

TEST(Strength, SteinbergGuinanAtTabulatedStates) {
  // Copper (Steinberg, Cochran & Guinan 1980; Steinberg 1996).
  const SteinbergGuinanStrength sg(
      {4.77e10, 1.2e8, 6.4e8, 36.0, 0.45, 1.35, -1.798e7, 1790.0, 1.5, 2.02, 383.0, 8930.0});
  struct Row {
    double eps, p, eta, t, g, y;
  };
  for (const Row& r : {Row{0.0, 0.0, 1.0, 300.0, 47700000000.0, 120000000.0},
                       Row{0.1, 1.0e10, 1.05, 500.0, 57386219981.88366, 286887423.43327},
                       // Hardening capped at Y_max = 640 MPa:
                       Row{2.0, 5.0e10, 1.2, 900.0, 100431931949.46945, 1347514390.9362776},
                       // Above the melt at eta = 1 (1790 K): no strength; compressed, T_m rises:
                       Row{0.0, 0.0, 1.0, 1800.0, 0.0, 0.0},
                       Row{0.0, 4.0e10, 1.2, 1800.0, 71545945559.57555, 179989800.14987558}}) {
    const StrengthState s = sgState(r.eps, r.p, r.eta, r.t);
    EXPECT_NEAR(sg.shearModulus(s), r.g, 1e-12 * r.g + 1e-6) << r.eps << " " << r.t;
    EXPECT_NEAR(sg.yieldStress(s), r.y, 1e-12 * r.y + 1e-6) << r.eps << " " << r.t;
  }
  EXPECT_NEAR(sg.meltTemperature(1.2 * 8930.0), 3159.0847020414008, 1e-9);
}

TEST(Strength, BadParametersAndUnknownModelsNameTheKey) {
  Catalog catalog;
  registerBuiltins(catalog);
  const BuildContext context = buildContext(catalog, 1);
  auto build = [&](const std::string& table) {
    const auto doc = SceneDocument::fromString("strength = " + table + "\n", "solid.toml");
    return context.makeStrength(doc->root().table("strength"), context);
  };
  auto message = [&](const std::string& table) {
    try {
      build(table);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(build("{ model = \"elastic-plastic\", G = 2.76e10, Y0 = 2.9e8 }")->describe(),
            "elastic-plastic G=27600000000 Y0=290000000");
  EXPECT_NE(message("{ model = \"elastic-plastic\", G = -2.76e10, Y0 = 2.9e8 }")
                .find("strength.G: must be > 0"),
            std::string::npos);
  EXPECT_NE(message("{ model = \"elastic-plastic\", G = 2.76e10, Y0 = -1.0 }")
                .find("strength.Y0: must be >= 0"),
            std::string::npos);
  const std::string unknown = message("{ model = \"johnson-cock\", G = 1.0 }");
  EXPECT_NE(unknown.find("unknown strength model 'johnson-cock'; did you mean 'johnson-cook'?"),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("elastic-plastic, johnson-cook, steinberg-guinan"), std::string::npos)
      << unknown;
  EXPECT_NE(message("{ model = \"johnson-cook\", G = 4.6e10, A = 9.0e7, B = 2.92e8, n = 0.31, "
                    "C = 0.025, m = 1.09, t_melt = 200.0, cv = 383.0 }")
                .find("t_melt: must exceed t_room"),
            std::string::npos);
  EXPECT_NE(message("{ model = \"steinberg-guinan\", G0 = 4.77e10, Y0 = 1.2e8, Y_max = 1.0e8, "
                    "beta = 36.0, n = 0.45, dG_dp = 1.35, dG_dT = -1.798e7, t_melt0 = 1790.0, "
                    "a = 1.5, gamma0 = 2.02, cv = 383.0, rho0 = 8930.0 }")
                .find("Y_max: must be >= Y0"),
            std::string::npos);
}

TEST(Strength, ASolidSceneIsCheckedWholeThenRefused) {
  const std::string scene = std::string(PECM_SOURCE_DIR) + "/scenes/paper/ex4.toml";
  auto check = [&](const std::string& sets) {
    return test::runPecm("check " + scene + " --set 'matter.0.class=\"solid\"' " + sets);
  };
  const std::string strength =
      "--set 'matter.0.strength={ model = \"elastic-plastic\", G = 4.6e10, Y0 = 9.0e7 }'";
  const auto refused = check(strength);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("matter.0.class: matter 'metal' is a solid, whose deviatoric "
                                "stress no method carries yet"),
            std::string::npos)
      << refused.output;
  // Before the refusal the whole scene is read: a bad parameter, a missing table and an
  // unknown key each get their own message.
  const auto badG = check(
      "--set 'matter.0.strength={ model = \"elastic-plastic\", G = -1.0, "
      "Y0 = 9.0e7 }'");
  EXPECT_EQ(badG.code, 2);
  EXPECT_NE(badG.output.find("matter.0.strength.G: must be > 0"), std::string::npos) << badG.output;
  const auto noTable = check("");
  EXPECT_EQ(noTable.code, 2);
  EXPECT_NE(noTable.output.find("matter.0.strength"), std::string::npos) << noTable.output;
  const auto typo = check(strength + " --set matter.0.damage=1.0");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.output.find("matter.0.damage"), std::string::npos) << typo.output;
  // A damage model on a fluid is not a key of a fluid.
  const auto fluid = test::runPecm("check " + scene + " --set matter.0.damage=1.0");
  EXPECT_EQ(fluid.code, 2);
  EXPECT_NE(fluid.output.find("matter.0.damage"), std::string::npos) << fluid.output;
}
