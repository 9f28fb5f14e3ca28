// Grad-h SPH (sph-gradh): its pair functions on their own, in the style of
// test_pair_physics.cpp (antisymmetry, the pair's momentum and total energy exchange conserved
// to round-off for any two smoothing lengths, a hand-computed viscosity, heat flowing from the
// hotter particle), and its h solve and whole runs: h_i solves rho_i h_i^D = m_i eta^D to 1e-10,
// a lattice whose h is perturbed comes back to the lattice's h, momentum to round-off and
// total energy to the integrator's error on periodic Sod, and convergence on sod-1d.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "framework/kernels/Kernels.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"
#include "physics/gradh/GradhPairPhysics.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

constexpr int D = 3;
using V3 = Vec<D>;

struct Particle {
  V3 x, v;
  GradhSide side;
  double h;
};

Particle randomParticle(std::mt19937& rng, double rho, double p) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.5, 1.5);
  Particle a;
  a.x = V3(u(rng), u(rng), u(rng)) * 1e-3;
  a.v = V3(u(rng), u(rng), u(rng)) * 3000.0;
  a.side.rho = rho * scale(rng);
  a.side.m = a.side.rho * 1e-9 * scale(rng);
  a.side.p = p * scale(rng);
  a.side.A = a.side.p / (scale(rng) * a.side.rho * a.side.rho);  // Omega in [0.5, 1.5]
  a.side.c = 1000.0 * scale(rng);
  a.side.u = 1e6 * scale(rng);
  a.side.alpha = 0.8 * scale(rng);
  a.h = 1.5e-3 * scale(rng);
  return a;
}

double relativeSum(double a, double b) {
  return std::abs(a + b) / std::max(std::abs(a), std::abs(b));
}

}  // namespace

TEST(Gradh, PairConservesMomentumAndEnergyForAnyTwoSmoothingLengths) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    const Particle i = randomParticle(rng, 15750.0, 2e10), j = randomParticle(rng, 2.0, 1e5);
    const V3 xij = i.x - j.x;
    const double r = xij.norm();
    const double Fi = kernelDerivative<CubicSplineKernel, D>(r, i.h);
    const double Fj = kernelDerivative<CubicSplineKernel, D>(r, j.h);
    for (double alphaU : {0.0, 1.0}) {
      const GradhPairOptions o{3.0, alphaU};
      const auto a = gradhPair<D>(o, i.side, j.side, V3(xij / r), V3(i.v - j.v), Fi, Fj);
      const auto b = gradhPair<D>(o, j.side, i.side, V3(-xij / r), V3(j.v - i.v), Fj, Fi);
      EXPECT_LT(
          (i.side.m * a.dv + j.side.m * b.dv).norm() / std::max((i.side.m * a.dv).norm(), 1e-300),
          1e-14)
          << seed;
      const double internal = i.side.m * a.de + j.side.m * b.de;
      const double kinetic = i.side.m * i.v.dot(a.dv) + j.side.m * j.v.dot(b.dv);
      EXPECT_LT(relativeSum(internal, kinetic), 1e-12) << seed;
      EXPECT_DOUBLE_EQ(a.signal, b.signal);
    }
  }
}

TEST(Gradh, SignalViscosityOfAHandComputedPair) {
  // c_i = 3, c_j = 1, w = -2, beta = 3: v_sig = 4 + 6 = 10; alpha (1 + 0.5)/2 = 0.75,
  // rho_i + rho_j = 5: Pi = -0.75 * 10 * (-2) / 5 = 3.
  GradhSide i, j;
  i.c = 3.0;
  j.c = 1.0;
  i.alpha = 1.0;
  j.alpha = 0.5;
  i.rho = 4.0;
  j.rho = 1.0;
  const SignalViscosity q = signalViscosity(i, j, -2.0, 3.0);
  EXPECT_DOUBLE_EQ(q.signal, 10.0);
  EXPECT_DOUBLE_EQ(q.pi, 3.0);
  // Receding: no viscosity, the signal speed is the sound speeds'.
  const SignalViscosity r = signalViscosity(i, j, 2.0, 3.0);
  EXPECT_EQ(r.pi, 0.0);
  EXPECT_DOUBLE_EQ(r.signal, 4.0);
}

TEST(Gradh, ConductivityFlowsFromTheHotterParticle) {
  GradhSide hot, cold;
  hot.rho = cold.rho = 1.0;
  hot.m = cold.m = 1.0;
  hot.p = 2.0;
  cold.p = 1.0;
  hot.u = 5.0;
  cold.u = 1.0;
  const double Fbar = kernelDerivative<CubicSplineKernel, 1>(0.7, 1.0);  // < 0
  ASSERT_LT(Fbar, 0.0);
  const double toHot = priceConductivity(hot, cold, Fbar, 1.0);
  EXPECT_LT(toHot, 0.0);
  EXPECT_DOUBLE_EQ(toHot, -priceConductivity(cold, hot, Fbar, 1.0));
  // v_u = sqrt(|2 - 1| / 1) = 1: du = 1 * 1 * 4 * Fbar / 1.
  EXPECT_DOUBLE_EQ(toHot, 4.0 * Fbar);
  EXPECT_EQ(priceConductivity(hot, cold, Fbar, 0.0), 0.0);
}

namespace {

// A uniform gas at rest on a periodic lattice (with jitter: an irregular one).
std::string uniformGas(double jitter) {
  return R"(
[run]
t_end = 1e-3
method = "sph-gradh"
[discretization]
dx = 0.01
h_over_dx = 1.2
jitter = )" +
         std::to_string(jitter) +
         R"(
[boundary]
x = "periodic"
[output]
every = 1e-3
[[matter]]
name = "gas"
class = "fluid"
region = { x = [0.0, 1.0] }
rho = 1.0
p = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
)";
}

// max_i |rho_i h_i^D - m_i eta^D| / (m_i eta^D) after a run.
double worstResidual(const Simulation<1>& sim, double eta) {
  double worst = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) {
    const double target = sim.cloud().m[i] * eta;
    worst = std::max(worst, std::abs(sim.density()[i] * sim.cloud().h[i] - target) / target);
  }
  return worst;
}

}  // namespace

TEST(Gradh, SmoothingLengthsSolveTheirEquationOnAnIrregularLattice) {
  test::TextScene g(uniformGas(0.3));
  Simulation<1> sim(g.scene, g.catalog);
  test::runWithoutOutput(sim);
  EXPECT_LT(worstResidual(sim, 1.2), 1e-10);
  // The kernel sum with each particle's h, by brute force over the periodic box [0, 1], is
  // the density the solve gives, and h solves its equation with it.
  const auto& c = sim.cloud();
  double worst = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      for (double shift : {-1.0, 0.0, 1.0}) {
        const double r = std::abs(c.x()[i] - c.x()[j] + shift);
        sum += c.m[j] * kernelValue<CubicSplineKernel, 1>(r, c.h[i]);
      }
    }
    worst = std::max(worst, std::abs(sum * c.h[i] - c.m[i] * 1.2) / (c.m[i] * 1.2));
    EXPECT_NEAR(sim.density()[i] / sum, 1.0, 1e-10) << i;
  }
  EXPECT_LT(worst, 1e-10);
  // The h of an irregular lattice differs from particle to particle.
  const auto [lo, hi] = std::minmax_element(sim.cloud().h.begin(), sim.cloud().h.end());
  EXPECT_GT(*hi / *lo, 1.05);
}

TEST(Gradh, PerturbedSmoothingLengthsComeBackToTheLattice) {
  test::TextScene a(uniformGas(0.0)), b(uniformGas(0.0));
  Simulation<1> reference(a.scene, a.catalog), perturbed(b.scene, b.catalog);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> factor(0.9, 1.3);
  for (double& h : perturbed.cloud().h) h *= factor(rng);
  test::runWithoutOutput(reference);
  test::runWithoutOutput(perturbed);
  const auto& h0 = reference.cloud().h;
  const auto& h1 = perturbed.cloud().h;
  for (std::size_t i = 0; i < h0.size(); ++i) {
    // The lattice's h: uniform, close to eta dx (the summed density of a lattice is m/dx to
    // the kernel's discretization error), and the perturbed run's is the same.
    EXPECT_NEAR(h0[i] / h0[0], 1.0, 1e-12);
    EXPECT_NEAR(h1[i] / h0[i], 1.0, 1e-10) << i;
  }
  EXPECT_NEAR(h0[0] / (1.2 * 0.01), 1.0, 1e-2);
  EXPECT_LT(worstResidual(perturbed, 1.2), 1e-10);
}

TEST(Gradh, PeriodicSodConservesMomentumAndEnergy) {
  test::SourceScene s("scenes/bench/sod-1d.toml",
                      {"run.method=\"sph-gradh\"", "discretization.n_left=200",
                       "discretization.h_over_dx=1.0", "integrator.cfl=1.0"});
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = test::runWithoutOutput(sim);
  EXPECT_LT(r.report.dPRel, 1e-13);
  // The integrator's error: measured -6.8e-5 at n_left = 200, halving with each doubling.
  EXPECT_LT(std::abs(r.report.dERel), 2e-4);
  EXPECT_GT(std::abs(r.report.dERel), 0.0);
  // The solve's counts at the end of the run (printed as "module gradh-density: ...").
  ASSERT_EQ(r.moduleReports.size(), 1u);
  long solves = 0, bounded = -1;
  double sums = 0.0;
  ASSERT_EQ(std::sscanf(r.moduleReports[0].c_str(),
                        "gradh-density: %ld solves, %ld bounded by their lists' reach or the cap, "
                        "%lf kernel sums per solve",
                        &solves, &bounded, &sums),
            3)
      << r.moduleReports[0];
  // One solve per particle and evaluation: three stages per step. The step-end summation is
  // the one of ERKStep's end-of-step evaluation (the same positions and starting h), taken,
  // not summed again, except after a reset (a wrap, an output): 3.36 per step measured.
  const long perStep = static_cast<long>(sim.cloud().size()) * r.steps;
  EXPECT_GE(solves, 3 * perStep);
  EXPECT_LT(solves, 4 * perStep);
  EXPECT_LT(bounded, solves / 10000);
  EXPECT_GT(sums, 1.0);  // measured 1.74: Newton from the step's h
  EXPECT_LT(sums, 4.0);
}

// The benchmark's fastest configuration: the leapfrog at cfl 0.9 with skin 0.5 (measured
// 4.43e-3 and 1.10e-3, order 1.00; SSP-RK3 at cfl 1.0 gives 4.24e-3 and 1.06e-3 in twice the
// time, docs/benchmarks.md), with one right-hand side per step.
TEST(Gradh, ConvergesOnSodWithTheLeapfrog) {
  auto run = [](int nLeft) {
    return test::runWithoutOutput(
        "scenes/bench/sod-1d.toml",
        {"run.method=\"sph-gradh\"", "discretization.n_left=" + std::to_string(nLeft),
         "discretization.h_over_dx=1.0", "integrator.type=\"leapfrog\"", "integrator.cfl=0.9",
         "discretization.skin=0.5"});
  };
  const RunSummary a = run(400), b = run(1600);
  EXPECT_EQ(b.rhsEvaluations, b.steps + 1);
  EXPECT_LT(b.report.errors.meanAbsRho, 1.2e-3);
  EXPECT_GE(std::log2(a.report.errors.meanAbsRho / b.report.errors.meanAbsRho) / 2.0, 0.9);
  EXPECT_LT(std::abs(b.report.dERel), 1e-5);  // measured 2.5e-6
  EXPECT_LT(b.report.dPRel, 1e-13);
}

TEST(Gradh, ConvergesOnSod) {
  const double e400 = test::sodMeanRho("sph-gradh", 400),
               e1600 = test::sodMeanRho("sph-gradh", 1600);
  // Measured 4.24e-3 and 1.06e-3 (order 1.00; docs/benchmarks.md); 5.08e-3 and 1.27e-3 with
  // the start from the scene's pressure.
  EXPECT_LT(e1600, 1.15e-3);
  EXPECT_GE(std::log2(e400 / e1600) / 2.0, 0.8);
}

TEST(Gradh, ASceneThatContradictsTheMethodIsRefusedByKey) {
  const std::string continuity =
      test::inputError("scenes/bench/sod-1d.toml",
                       {"run.method=\"sph-gradh\"", "discretization.density=\"continuity\""});
  EXPECT_NE(continuity.find("discretization.density"), std::string::npos) << continuity;
  EXPECT_NE(continuity.find("sums the density"), std::string::npos) << continuity;
  const std::string fixed =
      test::inputError("scenes/bench/sod-1d.toml",
                       {"run.method=\"sph-gradh\"", "discretization.smoothing=\"fixed\""});
  EXPECT_NE(fixed.find("discretization.smoothing"), std::string::npos) << fixed;
  // A start for the members that sum is no error for one that does not (one scene serves
  // every method), unless the scene itself says density = "continuity".
  EXPECT_EQ(test::inputError("scenes/bench/sod-1d.toml",
                             {"run.method=\"sph\"", "discretization.summation_start=\"pressure\""}),
            "no error");
  const std::string start = test::inputError(
      "scenes/bench/sod-1d.toml", {"run.method=\"sph\"", "discretization.density=\"continuity\"",
                                   "discretization.summation_start=\"pressure\""});
  EXPECT_NE(start.find("summation_start"), std::string::npos) << start;
  EXPECT_NE(start.find("density = \"continuity\""), std::string::npos) << start;
  EXPECT_EQ(test::inputError("scenes/bench/sod-1d.toml", {"run.method=\"sph-gradh\""}), "no error");
}
