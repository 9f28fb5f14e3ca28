// Godunov SPH (gsph): its Riemann solvers, limiter and pair sums on their own (equal states
// give the state itself, a hand-computed collision, the pair's momentum and total energy
// exchange conserved to round-off for any two sides), and whole runs: a uniform gas stays at
// rest, a static contact of density ratio 1000 stays at rest, momentum to round-off and total
// energy to the integrator's error on periodic Sod, convergence on sod-1d, and the paper's
// two-EOS contact (ex4) to t_end.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "framework/kernels/Kernels.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"
#include "physics/gsph/GsphPairPhysics.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

RiemannInput randomInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.1, 10.0);
  return {1000.0 * scale(rng), 500.0 * u(rng), 1e9 * scale(rng), 2000.0 * scale(rng)};
}

}  // namespace

TEST(Gsph, EqualStatesGiveTheStateItself) {
  std::mt19937 rng(5);
  for (int k = 0; k < 50; ++k) {
    const RiemannInput q = randomInput(rng);
    for (GsphSolver solver : {GsphSolver::Hllc, GsphSolver::Acoustic}) {
      const RiemannStar s = riemannStar(solver, q, q);
      EXPECT_NEAR(s.p / q.p, 1.0, 1e-14);
      EXPECT_NEAR(s.u, q.u, 1e-12 * q.c);
    }
  }
}

TEST(Gsph, HllcOfASymmetricCollision) {
  // rho 2, p 3, c 4 on both sides, u = +-U with U = 1: S_L = -U - c = -5, S* = 0 and
  // P* = p + rho (S_L - u_L)(S* - u_L) = 3 + 2 (-6)(-1) = 15.
  const RiemannStar s = hllcStar({2.0, 1.0, 3.0, 4.0}, {2.0, -1.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.p, 15.0);
  EXPECT_NEAR(s.u, 0.0, 1e-15);
  // A pressure step at rest: the contact moves toward the low pressure, P* between the two.
  const RiemannStar t = hllcStar({1.0, 0.0, 1.0, 1.2}, {0.125, 0.0, 0.1, 1.06});
  EXPECT_GT(t.u, 0.0);
  EXPECT_GT(t.p, 0.1);
  EXPECT_LT(t.p, 1.0);
  // Two sides that separate faster than they can hold: the floor min(p_L, p_R, 0) = 0.
  const RiemannStar v = hllcStar({1.0, -10.0, 1.0, 1.0}, {1.0, 10.0, 1.0, 1.0});
  EXPECT_EQ(v.p, 0.0);
}

TEST(Gsph, StarStateIsMirrorSymmetric) {
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    const RiemannInput L = randomInput(rng), R = randomInput(rng);
    for (GsphSolver solver : {GsphSolver::Hllc, GsphSolver::Acoustic}) {
      const RiemannStar a = riemannStar(solver, L, R);
      const RiemannStar b = riemannStar(solver, mirrored(R), mirrored(L));
      EXPECT_NEAR(a.p, b.p, 1e-12 * std::max(L.p, R.p));
      EXPECT_NEAR(a.u, -b.u, 1e-12 * (L.c + R.c));
    }
  }
}

TEST(Gsph, LimitedIncrementStaysBetweenTheTwoValues) {
  EXPECT_EQ(limitedIncrement(GsphLimiter::None, 1.0, 2.0), 0.0);
  EXPECT_EQ(limitedIncrement(GsphLimiter::Minmod, 1.0, 2.0), 1.0);
  EXPECT_EQ(limitedIncrement(GsphLimiter::Minmod, -3.0, -2.0), -2.0);
  EXPECT_DOUBLE_EQ(limitedIncrement(GsphLimiter::VanLeer, 1.0, 3.0), 1.5);
  for (GsphLimiter l : {GsphLimiter::Minmod, GsphLimiter::VanLeer}) {
    EXPECT_EQ(limitedIncrement(l, 1.0, -2.0), 0.0);  // an extremum
    EXPECT_EQ(limitedIncrement(l, 0.0, 2.0), 0.0);
    // Never past the other particle's value (2 x the half difference).
    for (double slope : {0.1, 1.0, 10.0, 1e6}) EXPECT_LE(limitedIncrement(l, slope, 1.0), 2.0);
  }
}

TEST(Gsph, PairConservesMomentumAndEnergyForAnyTwoSides) {
  constexpr int D = 3;
  using V3 = Vec<D>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.5, 1.5);
  for (int k = 0; k < 30; ++k) {
    const V3 xi(u(rng), u(rng), u(rng)), xj(u(rng), u(rng), u(rng));
    const V3 vi = 300.0 * V3(u(rng), u(rng), u(rng)), vj = 300.0 * V3(u(rng), u(rng), u(rng));
    const double mi = 2.0 * scale(rng), mj = 0.01 * scale(rng);
    const V3 xij = xi - xj;
    const double r = xij.norm();
    const V3 rhat = xij / r;
    const double hi = r * scale(rng), hj = r * scale(rng);
    const double Fi = kernelDerivative<CubicSplineKernel, D>(r, hi);
    const double Fj = kernelDerivative<CubicSplineKernel, D>(r, hj);
    const double Bi = 1e-3 * scale(rng), Bj = 1e-4 * scale(rng);
    const double G = gsphGeometry(Bi, Fi, Bj, Fj);
    // i's view: axis from i to j; j's view: the mirrored problem.
    const double ui = vi.dot(-rhat), uj = vj.dot(-rhat);
    const RiemannInput L{15750.0 * scale(rng), ui, 2e10 * scale(rng), 2520.0};
    const RiemannInput R{2.0 * scale(rng), uj, 1e5 * scale(rng), 760.0};
    const bool given = positiveOrientation<D>(V3(-rhat));
    EXPECT_NE(given, positiveOrientation<D>(rhat));
    const RiemannStar a = orientedStar(GsphSolver::Hllc, L, R, given);
    const RiemannStar b = orientedStar(GsphSolver::Hllc, mirrored(R), mirrored(L), !given);
    EXPECT_EQ(a.p, b.p);  // bitwise: one orientation for both owners
    EXPECT_EQ(a.u, -b.u);
    const auto qi = gsphPair<D>(a, G, mi, ui, rhat);
    const auto qj = gsphPair<D>(b, gsphGeometry(Bj, Fj, Bi, Fi), mj, -uj, V3(-rhat));
    const double size = std::max((mi * qi.dv).norm(), 1e-300);
    EXPECT_LT((mi * qi.dv + mj * qj.dv).norm() / size, 1e-15) << k;
    const double energy = mi * (qi.de + vi.dot(qi.dv)) + mj * (qj.de + vj.dot(qj.dv));
    EXPECT_LT(std::abs(energy) / (size * (vi.norm() + vj.norm())), 1e-14) << k;
  }
}

namespace {

// Two gases at rest in pressure equilibrium on one periodic lattice (equal spacing): density
// rho_left | rho_right, p = 1 (with jitter: an irregular lattice).
std::string contact(const std::string& method, double rhoLeft, double rhoRight) {
  return R"(
[run]
t_end = 0.05
method = ")" +
         method + R"("
[discretization]
dx = 0.01
h_over_dx = 1.2
[boundary]
x = "periodic"
[output]
every = 0.05
[[matter]]
name = "left"
class = "fluid"
region = { x = [0.0, 0.5] }
rho = )" +
         std::to_string(rhoLeft) +
         R"(
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
[[matter]]
name = "right"
class = "fluid"
region = { x = [0.5, 1.0] }
rho = )" +
         std::to_string(rhoRight) +
         R"(
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
)";
}

double largestSpeed(const Simulation<1>& sim) {
  double v = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i)
    v = std::max(v, std::abs(sim.cloud().v()[i]));
  return v;
}

}  // namespace

TEST(Gsph, UniformGasStaysAtRest) {
  test::TextScene g(contact("gsph", 1.0, 1.0));
  Simulation<1> sim(g.scene, g.catalog);
  const RunSummary r = test::runWithoutOutput(sim);
  EXPECT_GT(r.steps, 10);
  EXPECT_LT(largestSpeed(sim), 1e-13);
  // summation_start = "mass": the summed density is the scene's.
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) EXPECT_NEAR(sim.density()[i], 1.0, 1e-13);
}

TEST(Gsph, StaticContactOfDensityRatio1000StaysAtRest) {
  // Number-density volumes: V_i = 1 / n_i is the lattice's on both sides, so the density jump
  // is sharp (each particle's own mass over its volume), the pressure uniform, and the pair
  // forces of a uniform P* cancel. Mass-weighted grad-h SPH smooths the jump over the kernel
  // and pushes the contact apart (measured |v| below).
  test::TextScene g(contact("gsph", 1000.0, 1.0));
  Simulation<1> sim(g.scene, g.catalog);
  test::runWithoutOutput(sim);
  EXPECT_LT(largestSpeed(sim), 1e-10);
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) {
    const double rho0 = sim.cloud().matter[i] == 0 ? 1000.0 : 1.0;
    EXPECT_NEAR(sim.density()[i] / rho0, 1.0, 1e-12) << i;
  }
  test::TextScene s(contact("sph-gradh", 1000.0, 1.0));
  Simulation<1> gradh(s.scene, s.catalog);
  test::runWithoutOutput(gradh);
  EXPECT_GT(largestSpeed(gradh), 1e-3);
}

TEST(Gsph, PeriodicSodConservesMomentumAndEnergy) {
  test::SourceScene s("scenes/bench/sod-1d.toml",
                      {"run.method=\"gsph\"", "discretization.n_left=200",
                       "discretization.h_over_dx=1.0", "integrator.cfl=1.0"});
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = test::runWithoutOutput(sim);
  EXPECT_LT(r.report.dPRel, 1e-13);
  EXPECT_LT(std::abs(r.report.dERel), 2e-4);
  EXPECT_GT(std::abs(r.report.dERel), 0.0);
  ASSERT_EQ(r.moduleReports.size(), 2u);
  EXPECT_NE(r.moduleReports[1].find("gsph-hydro: 0 of "), std::string::npos) << r.moduleReports[1];
}

TEST(Gsph, ConvergesOnSod) {
  const double e400 = test::sodMeanRho("gsph", 400), e1600 = test::sodMeanRho("gsph", 1600);
  // Measured 4.39e-3 and 1.08e-3 (order 1.01) with the scene's start ("energy"); 5.91e-3 and
  // 1.48e-3 with gsph's own ("mass"; docs/benchmarks.md).
  EXPECT_LT(e1600, 1.2e-3);
  EXPECT_GE(std::log2(e400 / e1600) / 2.0, 0.8);
}

TEST(Gsph, RunsThePapersTwoEosContactToTheEnd) {
  // ex4: detonation products (ideal gamma 3) at 35 GPa against metal (linear Mie-Grueneisen)
  // at rest, dx = 2 mm.
  const RunSummary r = test::runWithoutOutput("scenes/paper/ex4.toml",
                                              {"run.method=\"gsph\"", "discretization.dx=2e-3"});
  EXPECT_NEAR(r.report.time, 5e-5, 1e-12);
  // Measured 10.3 (sph 48.7, crksph 53.6 at this dx) and 1.27.
  EXPECT_LT(r.report.errors.l1[0], 15.0);
  EXPECT_LT(r.report.gapMax, 1.3);
}
