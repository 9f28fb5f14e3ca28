// The exact two-material Riemann solver: Toro's five ideal-gas tests to the digits the book
// tabulates (Toro 2009, Tables 4.2 and 4.3), Rankine-Hugoniot residuals of the computed shocks,
// the Riemann invariants along computed rarefactions (checked by independent quadrature of the
// sampled fan), the c0 -> 0 limit of the linear Mie-Grueneisen EOS, a stiffened gas, vacuum.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "framework/exact/ExactRiemannSolver.hpp"
#include "framework/exact/Isentrope.hpp"
#include "materials/IdealGasEos.hpp"
#include "materials/LinearMieGruneisenEos.hpp"

using namespace pecm;

namespace {

// A stiffened gas, written here independently of the plugin: p = (g - 1) rho e - g p_inf.
class TestStiffenedGas final : public Eos {
 public:
  TestStiffenedGas(double g, double pInf) : g_(g), pInf_(pInf) {}
  std::string typeName() const override { return "test-stiffened-gas"; }
  std::string describe() const override { return "test"; }
  double pressure(double rho, double e) const override { return (g_ - 1) * rho * e - g_ * pInf_; }
  double soundSpeed(double rho, double e) const override {
    return std::sqrt(g_ * (pressure(rho, e) + pInf_) / rho);
  }
  double energyFromPressure(double rho, double p) const override {
    return (p + g_ * pInf_) / ((g_ - 1) * rho);
  }

 private:
  double g_, pInf_;
};

// The ideal gas as a general EOS (no gammaLawIndex): its isentropes are integrated.
class IntegratedIdealGas final : public Eos {
 public:
  explicit IntegratedIdealGas(double g) : gas_(g) {}
  std::string typeName() const override { return "integrated-ideal-gas"; }
  std::string describe() const override { return "test"; }
  double pressure(double rho, double e) const override { return gas_.pressure(rho, e); }
  double soundSpeed(double rho, double e) const override { return gas_.soundSpeed(rho, e); }
  Derivatives pressureDerivatives(double rho, double e) const override {
    return gas_.pressureDerivatives(rho, e);
  }
  double energyFromPressure(double rho, double p) const override {
    return gas_.energyFromPressure(rho, p);
  }

 private:
  IdealGasEos gas_;
};

RiemannSide side(const Eos& eos, double rho, double u, double p) {
  return {&eos, rho, u, eos.energyFromPressure(rho, p)};
}

// The ideal-gas wave function in closed form (Toro 2009, eqs. 4.6-4.7).
double idealWaveFunction(double g, double p, double rho, double pK) {
  if (p > pK) {
    const double A = 2.0 / ((g + 1.0) * rho), B = (g - 1.0) / (g + 1.0) * pK;
    return (p - pK) * std::sqrt(A / (p + B));
  }
  const double c = std::sqrt(g * pK / rho);
  return 2.0 * c / (g - 1.0) * (std::pow(p / pK, (g - 1.0) / (2.0 * g)) - 1.0);
}

struct ToroCase {
  double rhoL, uL, pL, rhoR, uR, pR;
  double pStar, uStar, rhoStarL, rhoStarR;
  double tolP, tolU, tolRho;  // half a unit of the last tabulated digit
};

// Rankine-Hugoniot residuals (mass, momentum, energy flux across the shock), relative.
void expectRankineHugoniot(const ExactRiemannSolver::SideSolution& s) {
  const double S = s.head;
  const FluidState& a = s.outer;
  const FluidState& b = s.star;
  const double ma = a.rho * (a.u - S), mb = b.rho * (b.u - S);
  EXPECT_LE(std::abs(ma - mb), 1e-10 * std::abs(ma));
  const double pa = a.p + ma * (a.u - S), pb = b.p + mb * (b.u - S);
  EXPECT_LE(std::abs(pa - pb), 1e-10 * std::abs(pa));
  const double ea = ma * (a.e + a.p / a.rho + 0.5 * (a.u - S) * (a.u - S));
  const double eb = mb * (b.e + b.p / b.rho + 0.5 * (b.u - S) * (b.u - S));
  EXPECT_LE(std::abs(ea - eb), 1e-10 * std::abs(ea));
}

// Samples the fan of one side densely and checks, by Simpson quadrature over the samples
// (independent of the solver's integrator), that it is an isentrope (de = p / rho^2 drho) and
// that u +- integral c / rho drho is constant (the Riemann invariant of the other family).
void expectIsentropicFan(const ExactRiemannSolver& solver, const Eos& eos, int sideIndex) {
  const auto& s = sideIndex == 0 ? solver.left() : solver.right();
  ASSERT_EQ(s.wave, ExactRiemannSolver::Wave::Rarefaction);
  const int n = 2000;  // even
  std::vector<FluidState> q(n + 1);
  for (int k = 0; k <= n; ++k) {
    q[k] = solver.sample(s.head + (s.tail - s.head) * k / n);
  }
  const double sign = sideIndex == 0 ? 1.0 : -1.0;
  double intE = 0.0, intU = 0.0;
  double maxDevE = 0.0, maxDevU = 0.0;
  for (int k = 2; k <= n; k += 2) {
    auto fe = [&](const FluidState& z) { return z.p / (z.rho * z.rho); };
    auto fu = [&](const FluidState& z) {
      return std::sqrt(eos.consistentSoundSpeed2(z.rho, z.e)) / z.rho;
    };
    // Simpson in rho over samples k-2, k-1, k (unequal spacing: use the general 3-point rule).
    auto simpson = [&](auto f) {
      const double x0 = q[k - 2].rho, x1 = q[k - 1].rho, x2 = q[k].rho;
      const double h0 = x1 - x0, h1 = x2 - x1;
      const double f0 = f(q[k - 2]), f1 = f(q[k - 1]), f2 = f(q[k]);
      return (h0 + h1) / 6.0 *
             ((2.0 - h1 / h0) * f0 + (h0 + h1) * (h0 + h1) / (h0 * h1) * f1 + (2.0 - h0 / h1) * f2);
    };
    intE += simpson(fe);
    intU += simpson(fu);
    maxDevE = std::max(maxDevE, std::abs(q[k].e - q[0].e - intE));
    maxDevU = std::max(maxDevU, std::abs(q[k].u + sign * intU - q[0].u));
  }
  const double c0 = s.cOuter;
  EXPECT_LT(maxDevU, 1e-8 * c0);
  EXPECT_LT(maxDevE, 1e-8 * std::max(std::abs(q[0].e), c0 * c0));
}

}  // namespace

TEST(ExactRiemann, ToroIdealGasTests) {
  IdealGasEos gas(1.4);
  const std::vector<ToroCase> cases = {
      {1.0, 0.0, 1.0, 0.125, 0.0, 0.1, 0.30313, 0.92745, 0.42632, 0.26557, 5e-6, 5e-6, 5e-6},
      {1.0, -2.0, 0.4, 1.0, 2.0, 0.4, 0.00189, 0.0, 0.02185, 0.02185, 5e-6, 5e-6, 5e-6},
      {1.0, 0.0, 1000.0, 1.0, 0.0, 0.01, 460.894, 19.5975, 0.57506, 5.99924, 5e-4, 5e-5, 5e-6},
      {1.0, 0.0, 0.01, 1.0, 0.0, 100.0, 46.0950, -6.19633, 5.99242, 0.57511, 5e-5, 5e-6, 5e-6},
      // Test 5's tabulated star state carries Toro's iteration tolerance (1e-6 relative): the
      // converged closed form gives p* = 1691.64696, u* = 8.689774 from the rounded inputs.
      {5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950, 1691.64, 8.68975, 14.2823, 31.0426,
       1e-2, 3e-5, 5e-5},
  };
  for (const ToroCase& c : cases) {
    ExactRiemannSolver solver(side(gas, c.rhoL, c.uL, c.pL), side(gas, c.rhoR, c.uR, c.pR));
    // The closed-form star condition holds to round-off at the computed p*.
    const double F = idealWaveFunction(1.4, solver.pStar(), c.rhoL, c.pL) +
                     idealWaveFunction(1.4, solver.pStar(), c.rhoR, c.pR) + c.uR - c.uL;
    EXPECT_LT(std::abs(F), 1e-10 * (std::abs(c.uL) + std::sqrt(1.4 * std::max(c.pL, c.pR))));
    EXPECT_NEAR(solver.pStar(), c.pStar, c.tolP);
    EXPECT_NEAR(solver.uStar(), c.uStar, c.tolU);
    EXPECT_NEAR(solver.left().star.rho, c.rhoStarL, c.tolRho);
    EXPECT_NEAR(solver.right().star.rho, c.rhoStarR, c.tolRho);
    EXPECT_FALSE(solver.cavity());
    for (const auto* s : {&solver.left(), &solver.right()}) {
      if (s->wave == ExactRiemannSolver::Wave::Shock) expectRankineHugoniot(*s);
    }
  }
}

TEST(ExactRiemann, IdealGasRarefactionMatchesClosedForm) {
  // Sod: the left fan in closed form, u = 2/(g+1) (c_L + xi), c = u - xi.
  IdealGasEos gas(1.4);
  ExactRiemannSolver solver(side(gas, 1.0, 0.0, 1.0), side(gas, 0.125, 0.0, 0.1));
  const double cL = std::sqrt(1.4);
  for (double xi : {-1.18, -0.9, -0.5, -0.2, -0.071}) {
    const FluidState q = solver.sample(xi);
    const double u = 2.0 / 2.4 * (cL + xi);
    const double c = u - xi;
    const double rho = std::pow(c / cL, 2.0 / 0.4);
    EXPECT_NEAR(q.u, u, 1e-10);
    EXPECT_NEAR(q.rho, rho, 1e-10);
    EXPECT_NEAR(q.p, std::pow(rho, 1.4), 1e-10);
  }
  expectIsentropicFan(solver, gas, 0);
}

TEST(ExactRiemann, MieGruneisenShocksAndFans) {
  // The paper's example 4: shock into the metal, rarefaction into the products (both readings).
  LinearMieGruneisenEos metal(1290.0, 5.0, 15750.0, LinearMieGruneisenEos::SoundSpeed::Consistent);
  LinearMieGruneisenEos products(6520.0, 3.0, 2470.0, LinearMieGruneisenEos::SoundSpeed::GammaLaw);
  IdealGasEos idealProducts(3.0);
  for (const Eos* right :
       {static_cast<const Eos*>(&products), static_cast<const Eos*>(&idealProducts)}) {
    ExactRiemannSolver solver(side(metal, 15750.0, 0.0, 1.0e6), side(*right, 2470.0, 0.0, 3.5e10));
    EXPECT_EQ(solver.left().wave, ExactRiemannSolver::Wave::Shock);
    EXPECT_EQ(solver.right().wave, ExactRiemannSolver::Wave::Rarefaction);
    expectRankineHugoniot(solver.left());
    expectIsentropicFan(solver, *right, 1);
    EXPECT_NEAR(solver.waveFunction(0, solver.pStar()) + solver.waveFunction(1, solver.pStar()),
                0.0, 1e-9 * solver.right().cOuter);
  }
}

TEST(ExactRiemann, MieGruneisenTendsToIdealGasAsC0Vanishes) {
  IdealGasEos gas(1.4);
  ExactRiemannSolver ideal(side(gas, 1.0, 0.0, 1.0), side(gas, 0.125, 0.0, 0.1));
  for (double c0 : {1e-2, 1e-4}) {
    LinearMieGruneisenEos left(c0, 1.4, 1.0, LinearMieGruneisenEos::SoundSpeed::Consistent);
    LinearMieGruneisenEos right(c0, 1.4, 0.125, LinearMieGruneisenEos::SoundSpeed::Consistent);
    ExactRiemannSolver mg(side(left, 1.0, 0.0, 1.0), side(right, 0.125, 0.0, 0.1));
    // The difference scales like c0^2.
    EXPECT_NEAR(mg.pStar(), ideal.pStar(), 5.0 * c0 * c0);
    EXPECT_NEAR(mg.uStar(), ideal.uStar(), 5.0 * c0 * c0);
  }
}

TEST(ExactRiemann, StiffenedGasWaterAirShockTube) {
  // Water at 1e9 Pa against air at 1e5 Pa (a standard two-material test): the shock into the
  // air and the fan into the water satisfy their jump and isentrope relations.
  TestStiffenedGas water(4.4, 6.0e8);
  IdealGasEos air(1.4);
  ExactRiemannSolver solver(side(water, 1000.0, 0.0, 1.0e9), side(air, 50.0, 0.0, 1.0e5));
  EXPECT_EQ(solver.left().wave, ExactRiemannSolver::Wave::Rarefaction);
  EXPECT_EQ(solver.right().wave, ExactRiemannSolver::Wave::Shock);
  expectRankineHugoniot(solver.right());
  expectIsentropicFan(solver, water, 0);
  // Stiffened-gas fan in closed form: c / c_L = (rho / rho_L)^((g-1)/2), Riemann invariant
  // u + 2 c / (g - 1) constant.
  const double cL = solver.left().cOuter;
  const FluidState q = solver.sample(0.5 * (solver.left().head + solver.left().tail));
  const double c = std::sqrt(water.consistentSoundSpeed2(q.rho, q.e));
  EXPECT_NEAR(c / cL, std::pow(q.rho / 1000.0, 1.7), 1e-10);
  EXPECT_NEAR(q.u + 2.0 * c / 3.4, 2.0 * cL / 3.4, 1e-8 * cL);
}

TEST(ExactRiemann, VacuumCriterionOfIdealGas) {
  // The paper's examples 1-3 (g = 3, c = 6000 m/s): vacuum iff dv >= 4 c / (g - 1) = 12000 m/s.
  IdealGasEos gas(3.0);
  ExactRiemannSolver ex1(side(gas, 2400, -3000, 2.88e10), side(gas, 2400, 3000, 2.88e10));
  EXPECT_FALSE(ex1.cavity());
  EXPECT_GT(ex1.pStar(), 0.0);
  EXPECT_NEAR(ex1.uStar(), 0.0, 1e-6);
  // g = 3 has the closed form p* = p (1 - dv / 12000)^3 for this symmetric case.
  EXPECT_NEAR(ex1.pStar(), 2.88e10 * std::pow(0.5, 3.0), 1e-6 * 2.88e10);
  ExactRiemannSolver ex2(side(gas, 2400, -6000, 2.88e10), side(gas, 2400, 6000, 2.88e10));
  EXPECT_NEAR(ex2.pStar(), 0.0, 1e-6 * 2.88e10);
  EXPECT_NEAR(ex2.left().star.u, 0.0, 1e-4);
  ExactRiemannSolver ex3(side(gas, 2400, -9000, 2.88e10), side(gas, 2400, 9000, 2.88e10));
  EXPECT_TRUE(ex3.cavity());
  EXPECT_NEAR(ex3.left().star.u, -3000.0, 1e-4);  // free surfaces at -+ (9000 - 6000)
  EXPECT_NEAR(ex3.right().star.u, 3000.0, 1e-4);
  EXPECT_EQ(ex3.sample(0.0).rho, 0.0);
  EXPECT_GT(ex3.sample(-3100.0).rho, 0.0);
}

TEST(ExactRiemann, GammaLawIsentropesInClosedFormMatchTheIntegration) {
  for (const double g : {1.4, 5.0 / 3.0, 3.0}) {
    const IdealGasEos closed(g);
    const IntegratedIdealGas integrated(g);
    const double rho = 2400.0, e = closed.energyFromPressure(rho, 2.88e10);
    const Isentrope a(closed, rho, e), b(integrated, rho, e);
    for (const double ratio : {0.9, 0.5, 1e-2, 1e-6}) {
      const auto x = a.expandToPressure(ratio * 2.88e10), y = b.expandToPressure(ratio * 2.88e10);
      EXPECT_FALSE(x.ended || y.ended) << g << " " << ratio;
      EXPECT_NEAR(x.point.rho / y.point.rho, 1.0, 1e-8) << g << " " << ratio;
      EXPECT_NEAR(x.point.e / y.point.e, 1.0, 1e-8) << g << " " << ratio;
      EXPECT_NEAR(x.point.w / y.point.w, 1.0, 1e-8) << g << " " << ratio;
      EXPECT_NEAR(x.point.c / y.point.c, 1.0, 1e-8) << g << " " << ratio;
      EXPECT_NEAR(x.point.p / (ratio * 2.88e10), 1.0, 1e-12) << g << " " << ratio;
      // The closed form is the isentrope (to round-off); the integration's error grows to
      // 2.2e-9 in rho at 1e-6 of the pressure (gamma = 3).
      EXPECT_NEAR(x.point.rho / (rho * std::pow(ratio, 1.0 / g)), 1.0, 1e-13) << g << " " << ratio;
    }
    // Down to vacuum: both end where c = 1e-11 c_K, with w -> 2 c_K / (gamma - 1).
    const auto x = a.expandToPressure(0.0), y = b.expandToPressure(0.0);
    EXPECT_TRUE(x.ended && y.ended) << g;
    EXPECT_NEAR(x.point.c / a.start().c, 1e-11, 1e-20) << g;
    EXPECT_LE(y.point.c, 1e-11 * b.start().c) << g;
    EXPECT_NEAR(x.point.w / y.point.w, 1.0, 1e-9) << g;
    // The Riemann solutions built on each agree (a shock and a fan: Sod's states scaled).
    const ExactRiemannSolver sa(side(closed, 1.0, 0.0, 1.0), side(closed, 0.125, 0.0, 0.1));
    const ExactRiemannSolver sb(side(integrated, 1.0, 0.0, 1.0), side(integrated, 0.125, 0.0, 0.1));
    EXPECT_NEAR(sa.pStar() / sb.pStar(), 1.0, 1e-9) << g;
    EXPECT_NEAR(sa.uStar() / sb.uStar(), 1.0, 1e-9) << g;
    for (const double xi : {-1.0, -0.5, -0.1}) {
      EXPECT_NEAR(sa.sample(xi).rho / sb.sample(xi).rho, 1.0, 1e-9) << g << " " << xi;
    }
  }
}

TEST(ExactRiemann, ASteepGammaLawIsSolvedWithoutIntegration) {
  // Example 3 with gamma = 370 on the right (a fuzzed scene, a typo for 3.70): integrating its
  // isentropes took 11 s in `pecm check`; in closed form it is immediate.
  const IdealGasEos g3(3.0), g370(370.0);
  const auto start = std::chrono::steady_clock::now();
  const ExactRiemannSolver s(side(g3, 2400.0, -9000.0, 2.88e10),
                             side(g370, 2400.0, 9000.0, 2.88e10));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);
  // The escape speeds 2 c_K / (gamma - 1), 6000 and 361 m/s, sum to less than the 18000 m/s at
  // which the sides separate: a cavity.
  EXPECT_TRUE(s.cavity());
}
