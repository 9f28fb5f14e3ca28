// The ARKODE wrapper on y' = lambda y (known solution y0 exp(lambda t)): each Butcher table
// converges at its order with fixed CFL steps, and the adaptive mode meets its tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/time/ArkodeIntegrator.hpp"
#include "framework/time/ButcherTables.hpp"

using namespace pecm;

namespace {

// Error at t = 1 of y' = -y^2, y(0) = 1 (y = 1 / (1 + t)), with steps dt (stable step dt / cfl
// at cfl = 0.5). Nonlinear, so that a stage reused where it should be recomputed lowers the
// accuracy. Also checks that every step takes one right-hand side per stage.
double errorWithStep(const std::string& table, double dt) {
  std::vector<double> y{1.0, 2.0};
  IntegratorSettings s;
  s.table = table;
  s.cfl = 0.5;
  long calls = 0;
  ArkodeIntegrator integ(
      y.data(), y.size(), 0.0, s,
      [&calls](double, const double* u, double* du) {
        ++calls;
        du[0] = -u[0] * u[0];
        du[1] = -u[1];
      },
      [dt](double, const double*) { return dt / 0.5; });
  while (integ.time() < 1.0 - 1e-14) integ.step(1.0);
  EXPECT_NEAR(integ.time(), 1.0, 1e-14);
  EXPECT_NEAR(integ.lastStep(), dt, 1e-12);  // the stop time falls on a step boundary
  ARKodeButcherTable t = makeButcherTable(table);
  const bool fsal = table == "ARKODE_BOGACKI_SHAMPINE_4_2_3";  // the last stage is the next first
  EXPECT_EQ(calls, integ.steps() * (t->stages - (fsal ? 1 : 0)) + 1) << table;
  ARKodeButcherTable_Free(t);
  return std::abs(y[0] - 0.5);
}

}  // namespace

TEST(ArkodeIntegrator, TablesConvergeAtTheirOrder) {
  for (auto [table, order] :
       std::vector<std::pair<std::string, int>>{{"forward-euler", 1},
                                                {"ssprk2", 2},
                                                {"ssprk3", 3},
                                                {"ssprk43", 3},
                                                {"ssprk104", 4},
                                                {"rk4", 4},
                                                {"ARKODE_HEUN_EULER_2_1_2", 2},
                                                {"ARKODE_BOGACKI_SHAMPINE_4_2_3", 3}}) {
    const double e1 = errorWithStep(table, 1.0 / 16);
    const double e2 = errorWithStep(table, 1.0 / 32);
    const double observed = std::log2(e1 / e2);
    EXPECT_NEAR(observed, order, 0.15) << table << ": errors " << e1 << ", " << e2;
  }
}

namespace {

// Upwind advection of a step on a periodic line, u_i' = -(u_i - u_{i-1}) / dx at speed 1:
// forward Euler keeps it within [0, 1] up to dt = dx, so a table with SSP coefficient C does
// up to dt = C dx. Returns the largest excursion beyond [0, 1] over 40 steps.
double overshootOfUpwindStep(const std::string& table, double cfl) {
  constexpr int n = 64;
  const double dx = 1.0 / n;
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i) u[i] = (i >= n / 4 && i < n / 2) ? 1.0 : 0.0;
  IntegratorSettings s;
  s.table = table;
  s.cfl = cfl;
  ArkodeIntegrator integ(
      u.data(), n, 0.0, s,
      [dx](double, const double* v, double* dv) {
        for (int i = 0; i < n; ++i) dv[i] = -(v[i] - v[(i + n - 1) % n]) / dx;
      },
      [dx](double, const double*) { return dx; });
  double excursion = 0.0;
  for (int step = 0; step < 40; ++step) {
    integ.step(1e9);
    for (double v : u) excursion = std::max({excursion, v - 1.0, -v});
  }
  return excursion;
}

}  // namespace

// Each SSP table at its coefficient keeps the step monotone (to round-off). On this linear
// problem the bound is tight for ssprk3 and ssprk43 (their linear threshold equals C), so a
// wrong coefficient in either table leaves [0, 1]; ssprk104 run by ERKStep of SUNDIALS 6.4
// (its last stage reused as the next first one) leaves it by 7e4 at cfl 6 and by 91 at 5.8.
TEST(ArkodeIntegrator, SspTablesAreMonotoneUpToTheirCoefficient) {
  EXPECT_LT(overshootOfUpwindStep("ssprk3", 1.0), 1e-14);
  EXPECT_LT(overshootOfUpwindStep("ssprk43", 2.0), 1e-14);
  EXPECT_LT(overshootOfUpwindStep("ssprk104", 6.0), 1e-14);
  EXPECT_DOUBLE_EQ(sspCoefficient("ssprk3"), 1.0);
  EXPECT_DOUBLE_EQ(sspCoefficient("ssprk43"), 2.0);
  EXPECT_DOUBLE_EQ(sspCoefficient("ssprk104"), 6.0);
  auto settings = [](const char* table, double cfl) {
    IntegratorSettings s;
    s.table = table;
    s.cfl = cfl;
    return s;
  };
  EXPECT_THROW(checkCfl(settings("ssprk3", 1.5)), InputError);
  EXPECT_THROW(checkCfl(settings("ssprk104", 6.5)), InputError);
  EXPECT_NO_THROW(checkCfl(settings("ssprk104", 6.0)));
}

TEST(ArkodeIntegrator, AdaptiveMeetsTolerance) {
  std::vector<double> y{1.0};
  IntegratorSettings s;
  s.table = "ARKODE_BOGACKI_SHAMPINE_4_2_3";
  s.step = "adaptive";
  s.rtol = 1e-8;
  s.atol = 1e-12;
  ArkodeIntegrator integ(
      y.data(), 1, 0.0, s, [](double, const double* u, double* du) { du[0] = -u[0]; },
      [](double, const double*) { return 1e9; });
  while (integ.time() < 1.0 - 1e-14) integ.step(1.0);
  EXPECT_NEAR(y[0], std::exp(-1.0), 1e-6);
  EXPECT_GT(integ.steps(), 10);
}

TEST(ArkodeIntegrator, RejectsBadSettings) {
  std::vector<double> y{1.0};
  IntegratorSettings s;
  s.table = "ssprk3";
  s.step = "adaptive";  // ssprk3 has no embedding
  auto rhs = [](double, const double* u, double* du) { du[0] = -u[0]; };
  auto stable = [](double, const double*) { return 1.0; };
  EXPECT_THROW(ArkodeIntegrator(y.data(), 1, 0.0, s, rhs, stable), InputError);
  s.step = "cfl";
  s.table = "no-such-table";
  EXPECT_THROW(ArkodeIntegrator(y.data(), 1, 0.0, s, rhs, stable), InputError);
  // A callback exception crosses ARKODE and comes back.
  s.table = "ssprk3";
  ArkodeIntegrator integ(
      y.data(), 1, 0.0, s, [](double, const double*, double*) { throw UnstableError("boom"); },
      stable);
  EXPECT_THROW(integ.step(1.0), UnstableError);
}

// Step rejection: forward Euler on y' = -10 y with a "stable step" of 0.3 overshoots to
// y = -2 y0; a state y < 0 is declared non-physical, so each step is undone and retried with
// half the step until y stays positive (dt = 0.075: y -> 0.25 y). The stages seen by the
// right-hand side are never negative, the state after each step is, and the rejections count.
TEST(ArkodeIntegrator, RejectsNonPhysicalStepsAndHalves) {
  std::vector<double> y{1.0};
  IntegratorSettings s;
  s.table = "forward-euler";
  s.cfl = 1.0;
  auto validate = [](double, const double* u) {
    if (u[0] < 0.0) throw NonPhysicalStateError("y < 0");
  };
  ArkodeIntegrator integ(
      y.data(), 1, 0.0, s,
      [](double, const double* u, double* du) {
        if (u[0] < 0.0) throw NonPhysicalStateError("y < 0 at a stage");
        du[0] = -10.0 * u[0];
      },
      [](double, const double*) { return 0.3; }, validate);
  integ.step(1.0);
  EXPECT_NEAR(integ.time(), 0.075, 1e-15);
  EXPECT_NEAR(y[0], 0.25, 1e-15);
  EXPECT_EQ(integ.rejectedSteps(), 2);  // 0.3 -> y = -2, 0.15 -> y = -0.5, 0.075 accepted
  // A step that no halving rescues is undone and reported.
  ArkodeIntegrator never(
      y.data(), 1, integ.time(), s, [](double, const double*, double* du) { du[0] = -1.0; },
      [](double, const double*) { return 1.0; },
      [](double, const double*) { throw NonPhysicalStateError("never physical"); });
  const double before = y[0];
  EXPECT_THROW(never.step(10.0), NonPhysicalStateError);
  EXPECT_EQ(y[0], before);
  EXPECT_EQ(never.rejectedSteps(), ArkodeIntegrator::kMaxHalvings);
}
