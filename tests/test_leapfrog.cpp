// The leapfrog (kick-drift-kick) on problems with known solutions: the harmonic oscillator
// x'' = -x converges at order 2 with one right-hand side per step and keeps its energy bounded
// over a thousand periods (the scheme is symplectic when the force depends on x only); the
// kicked entries beyond the velocities (density, energy) follow their rates at order 2; a step
// that is not physical is undone and halved.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/time/LeapfrogIntegrator.hpp"

using namespace pecm;

namespace {

// State (x, v, u) with x' = v, v' = -x, u' = x^2: u(t) = (t - sin t cos t) / 2 for x = sin t.
struct Oscillator {
  std::vector<double> y{0.0, 1.0, 0.0};
  long calls = 0;
  LeapfrogIntegrator integrator(double dt) {
    IntegratorSettings s;
    s.type = "leapfrog";
    s.cfl = 1.0;
    return LeapfrogIntegrator(
        y.data(), y.size(), 1, 0.0, s,
        [this](double, const double* u, double* du) {
          ++calls;
          du[0] = u[1];
          du[1] = -u[0];
          du[2] = u[0] * u[0];
        },
        [dt](double, const double*) { return dt; });
  }
};

double errorAtTwo(double dt, double* uError = nullptr) {
  Oscillator o;
  LeapfrogIntegrator integ = o.integrator(dt);
  while (integ.time() < 2.0 - 1e-14) integ.step(2.0);
  EXPECT_DOUBLE_EQ(integ.time(), 2.0);
  EXPECT_EQ(o.calls, integ.steps() + 1);  // one per step and the first
  EXPECT_EQ(integ.rhsEvaluations(), o.calls);
  if (uError) *uError = std::abs(o.y[2] - (2.0 - std::sin(2.0) * std::cos(2.0)) / 2.0);
  return std::hypot(o.y[0] - std::sin(2.0), o.y[1] - std::cos(2.0));
}

}  // namespace

TEST(Leapfrog, ConvergesAtOrderTwoWithOneEvaluationPerStep) {
  double u1 = 0.0, u2 = 0.0;
  const double e1 = errorAtTwo(1.0 / 16, &u1);
  const double e2 = errorAtTwo(1.0 / 32, &u2);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(u1 / u2), 2.0, 0.2) << u1 << " " << u2;
}

TEST(Leapfrog, KeepsTheOscillatorsEnergyBounded) {
  Oscillator o;
  LeapfrogIntegrator integ = o.integrator(0.1);
  const double tEnd = 2000.0 * std::numbers::pi;
  double worst = 0.0;
  while (integ.time() < tEnd - 1e-9) {
    integ.step(tEnd);
    worst = std::max(worst, std::abs(0.5 * (o.y[0] * o.y[0] + o.y[1] * o.y[1]) - 0.5));
  }
  // Bounded at O(dt^2) (measured 1.25e-3, dt^2 / 8), no drift over 62832 steps; a wrong
  // drift (the predicted velocity in place of the half-step one) grows it to 11.5.
  EXPECT_LT(worst, 2e-3);
}

// The same halving as ARKODE's fixed steps: y' = -10 y (kicked) with a stable step of 0.3;
// an evaluation at y < 0 is not physical (the predicted state is 1 - 10 dt), so the step
// halves twice, to 0.075: y_half = 1 - 0.0375 * 10 = 0.625, y_pred = 0.25, y = 0.625 - 0.0375 *
// 2.5 = 0.53125. A step that no halving rescues is undone and reported.
TEST(Leapfrog, RejectsNonPhysicalStepsAndHalves) {
  std::vector<double> y{0.0, 1.0};  // no position (positions = 0): everything is kicked
  IntegratorSettings s;
  s.type = "leapfrog";
  s.cfl = 1.0;
  auto rhs = [](double, const double* u, double* du) {
    if (u[1] < 0.0) throw NonPhysicalStateError("y < 0");
    du[0] = 0.0;
    du[1] = -10.0 * u[1];
  };
  LeapfrogIntegrator integ(y.data(), y.size(), 0, 0.0, s, rhs,
                           [](double, const double*) { return 0.3; });
  integ.step(1.0);
  EXPECT_EQ(integ.rejectedSteps(), 2);
  EXPECT_NEAR(integ.time(), 0.075, 1e-15);
  EXPECT_NEAR(y[1], 0.53125, 1e-15);
  LeapfrogIntegrator never(
      y.data(), y.size(), 0, integ.time(), s, rhs, [](double, const double*) { return 1.0; },
      [](double, const double*) { throw NonPhysicalStateError("never physical"); });
  const double before = y[1];
  EXPECT_THROW(never.step(10.0), NonPhysicalStateError);
  EXPECT_EQ(y[1], before);
  EXPECT_EQ(never.rejectedSteps(), TimeIntegrator::kMaxHalvings);
  s.step = "adaptive";
  EXPECT_THROW(LeapfrogIntegrator(y.data(), y.size(), 0, 0.0, s, rhs, {}), InputError);
}
