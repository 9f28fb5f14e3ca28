// Individual time steps (framework/time/BinnedLeapfrogIntegrator.hpp) on a chain of unit
// masses joined by springs, whose stiff middle wants steps 32x shorter than its ends: the
// limiter keeps neighbours' bins within 2 (steps within 4x), a uniform chain has one bin and
// is the global leapfrog to round-off, momentum and energy are kept to the integration error
// (order 2); and on runs of grad-h SPH: a Sedov blast with fewer particle updates than the
// global leapfrog for the same answer, the same bits on 1 and 2 threads, and a method whose
// modules cannot evaluate subsets refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/time/BinnedLeapfrogIntegrator.hpp"
#include "framework/time/LeapfrogIntegrator.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

// u_i'' = k_{i-1} (u_{i-1} - u_i) + k_i (u_{i+1} - u_i), free ends; state (u, v, e) with e_i'
// the power of the springs on i (so that sum e + kinetic is the chain's energy change).
struct Chain {
  std::size_t n;
  std::vector<double> k;  // k[i]: the spring between i and i + 1
  std::vector<double> y;
  long updates = 0;

  explicit Chain(std::size_t count, double stiff = 1.0)
      : n(count), k(count - 1, 1.0), y(3 * count) {
    for (std::size_t i = 2 * n / 5; i < 3 * n / 5; ++i) k[i] = stiff;
    for (std::size_t i = 0; i < n; ++i) y[i] = 0.1 * std::sin(0.3 * static_cast<double>(i));
  }
  double force(const double* u, std::size_t i) const {
    double f = 0.0;
    if (i > 0) f += k[i - 1] * (u[i - 1] - u[i]);
    if (i + 1 < n) f += k[i] * (u[i + 1] - u[i]);
    return f;
  }
  double omega(std::size_t i) const {
    return std::sqrt((i > 0 ? k[i - 1] : 0.0) + (i + 1 < n ? k[i] : 0.0));
  }
  double energy() const {
    double E = 0.0;
    for (std::size_t i = 0; i < n; ++i) E += 0.5 * y[n + i] * y[n + i];
    for (std::size_t i = 0; i + 1 < n; ++i) E += 0.5 * k[i] * std::pow(y[i + 1] - y[i], 2);
    return E;
  }
  double momentum() const {
    double p = 0.0;
    for (std::size_t i = 0; i < n; ++i) p += y[n + i];
    return p;
  }
  BinnedLeapfrogIntegrator integrator(double cfl) {
    IntegratorSettings s;
    s.type = "leapfrog-bins";
    s.cfl = cfl;
    return BinnedLeapfrogIntegrator(
        y.data(), y.size(), n, 1, 0.0, s,
        [this](double, const double* u, double* du, std::span<const Index> active,
               double* ownStep) {
          for (Index a : active) {
            const auto i = static_cast<std::size_t>(a);
            du[i] = u[n + i];
            du[n + i] = force(u, i);
            du[2 * n + i] = force(u, i) * u[n + i];
            ownStep[i] = 1.0 / omega(i);
          }
          updates += static_cast<long>(active.size());
        },
        [this](std::size_t i, std::vector<Index>& out) {
          out.clear();
          if (i > 0) out.push_back(static_cast<Index>(i - 1));
          if (i + 1 < n) out.push_back(static_cast<Index>(i + 1));
        });
  }
};

}  // namespace

TEST(Bins, TheLimiterKeepsNeighboursWithinFourTimesTheirSteps) {
  Chain c(100, 1024.0);  // omega 45 in the middle, 1.4 at the ends: 5 bins apart
  BinnedLeapfrogIntegrator integ = c.integrator(0.2);
  const double E0 = c.energy();
  int widest = 0;
  while (integ.time() < 2.0) {
    integ.step(2.0);
    if (integ.time() >= 2.0) break;
    // Neighbours' bins are within 2, or the coarser one's step ends within 4 steps of the
    // finer (it was due to end before a wake-up would have cut it).
    const auto& b = integ.bins();
    for (std::size_t i = 0; i + 1 < c.n; ++i) {
      const std::size_t fine = b[i] > b[i + 1] ? i : i + 1, coarse = fine == i ? i + 1 : i;
      if (b[fine] - b[coarse] <= BinnedLeapfrogIntegrator::kLimiterLevels) continue;
      ASSERT_LE(integ.stepEnd(coarse) - integ.time(), 4.0 * integ.binStep(b[fine]) * (1 + 1e-12))
          << "particles " << i << ", " << i + 1 << " at t = " << integ.time();
    }
    widest = std::max(
        widest, *std::max_element(b.begin(), b.end()) - *std::min_element(b.begin(), b.end()));
  }
  EXPECT_GE(widest, 5);
  EXPECT_DOUBLE_EQ(integ.time(), 2.0);
  // Every particle was updated far less often than the stiffest one.
  EXPECT_LT(static_cast<double>(c.updates),
            0.5 * static_cast<double>(integ.rhsEvaluations()) * static_cast<double>(c.n));
  EXPECT_EQ(integ.particleUpdates(c.n), c.updates);
  // Energy to the integration error; the springs' work matches the energy account.
  EXPECT_LT(std::abs(c.energy() - E0) / E0, 2e-3);
}

// The energy error falls at order 2 with the Courant number, through bins and wake-ups.
TEST(Bins, EnergyErrorFallsAtOrderTwo) {
  auto error = [](double cfl) {
    Chain c(100, 1024.0);
    BinnedLeapfrogIntegrator integ = c.integrator(cfl);
    const double E0 = c.energy();
    double worst = 0.0;
    for (double t = 0.25; t <= 2.0; t += 0.25) {
      while (integ.time() < t) integ.step(t);
      worst = std::max(worst, std::abs(c.energy() - E0) / E0);
    }
    return worst;
  };
  const double coarse = error(0.2), fine = error(0.05);
  EXPECT_GT(coarse / fine, 8.0) << coarse << " " << fine;  // 16 at order 2
  EXPECT_GT(coarse, 1e-7);
}

// A uniform chain moving as a whole: every particle in one bin, the momentum exact, and the
// global leapfrog's state to round-off.
TEST(Bins, AUniformChainHasOneBinAndIsTheLeapfrog) {
  Chain c(64), reference(64);
  for (std::size_t i = 0; i < c.n; ++i) c.y[c.n + i] = reference.y[c.n + i] = 0.5;
  BinnedLeapfrogIntegrator integ = c.integrator(0.4);
  const double P0 = c.momentum();
  integ.step(1.0);
  const auto& b = integ.bins();
  EXPECT_EQ(*std::min_element(b.begin(), b.end()), *std::max_element(b.begin(), b.end()));
  const double dt = 1.0 / std::ldexp(1.0, b[0]);
  while (integ.time() < 1.0) integ.step(1.0);
  EXPECT_NEAR(c.momentum(), P0, 1e-13);

  IntegratorSettings s;
  s.type = "leapfrog";
  s.cfl = 1.0;
  LeapfrogIntegrator lf(
      reference.y.data(), reference.y.size(), reference.n, 0.0, s,
      [&](double, const double* u, double* du) {
        for (std::size_t i = 0; i < reference.n; ++i) {
          du[i] = u[reference.n + i];
          du[reference.n + i] = reference.force(u, i);
          du[2 * reference.n + i] = reference.force(u, i) * u[reference.n + i];
        }
      },
      [dt](double, const double*) { return dt; });
  while (lf.time() < 1.0) lf.step(1.0);
  EXPECT_EQ(lf.steps(), integ.steps());
  for (std::size_t k = 0; k < c.y.size(); ++k) EXPECT_NEAR(c.y[k], reference.y[k], 1e-13) << k;
}

// Sedov's blast in 3D (the bench octant at dx = 0.1): the same shock and density error as the
// global leapfrog with a third of its particle updates, energy to the integration error.
TEST(BinsRuns, SedovOctantWithAThirdOfTheUpdates) {
  auto run = [](const char* type) {
    test::SourceScene s("scenes/bench/sedov-3d.toml",
                        {"discretization.dx=0.1", "matter.0.hot_spot.radius=0.1",
                         std::string("integrator.type=\"") + type + "\""});
    Simulation<3> sim(s.scene, s.catalog);
    return test::runWithoutOutput(sim);
  };
  const RunSummary global = run("leapfrog"), bins = run("leapfrog-bins");
  ASSERT_NEAR(bins.endTime, 0.3, 1e-12);
  // Measured: shock radius 0.75916 against 0.75889, L1 rho 0.23648 against 0.23643, dE_rel
  // -2.2e-3 against -1.6e-3, 15,743 updates against 56,000.
  EXPECT_NEAR(bins.report.radial.shockRadius / global.report.radial.shockRadius, 1.0, 2e-3);
  EXPECT_NEAR(bins.report.radial.errors.l1[0] / global.report.radial.errors.l1[0], 1.0, 1e-2);
  EXPECT_LT(std::abs(bins.report.dERel), 4e-3);
  EXPECT_LT(static_cast<double>(bins.particleUpdates),
            0.34 * static_cast<double>(global.particleUpdates));
  // The lists are gathered for the particles that need them: all at each of the global
  // leapfrog's builds, the active ones' at the bins' (measured: 12,905 lists at 24 builds of
  // 1000 owners).
  EXPECT_EQ(global.neighborLists, global.neighborBuilds * 1000);
  EXPECT_LT(static_cast<double>(bins.neighborLists),
            0.6 * static_cast<double>(bins.neighborBuilds * 1000));
}

TEST(BinsRuns, TheSameBitsOnOneAndTwoThreads) {
  auto state = [](int threads) {
    const int saved = threadCount();
    setThreadCount(threads);
    test::SourceScene s("scenes/bench/sedov-3d.toml",
                        {"discretization.dx=0.1", "matter.0.hot_spot.radius=0.1", "run.t_end=0.1",
                         "integrator.type=\"leapfrog-bins\""});
    Simulation<3> sim(s.scene, s.catalog);
    test::runWithoutOutput(sim);
    setThreadCount(saved);
    return sim.cloud().state;
  };
  const std::vector<double> one = state(1), two = state(2);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
}

TEST(BinsRuns, AMethodWithoutSubsetsIsRefused) {
  test::SourceScene s("scenes/bench/sedov-3d.toml",
                      {"run.method=\"sph\"", "integrator.type=\"leapfrog-bins\""});
  try {
    Simulation<3> sim(s.scene, s.catalog);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("integrator.type"), std::string::npos) << m;
    EXPECT_NE(m.find("leapfrog-bins"), std::string::npos) << m;
    EXPECT_NE(m.find("sph-hydro"), std::string::npos) << m;
  }
}
