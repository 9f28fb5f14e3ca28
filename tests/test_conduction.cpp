// Heat conduction (physics/conduction/HeatConduction.hpp) against exact diffusion solutions:
// a Gaussian pulse (scenes/multiphysics/conduction-pulse.toml) with L1 converging with dx, two
// conductivities in contact against the erf solution (conduction-contact.toml), the implicit
// path (ARKStep IMEX, matrix-free GMRES) at steps far above the explicit diffusion limit, and
// energy conserved by the pair form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/base/Errors.hpp"
#include "physics/conduction/HeatConduction.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

constexpr double kRho = 1000.0, kCv = 1000.0;

struct ConductionRun {
  RunSummary summary;
  double l1 = 0.0;         // L1 of e against the exact solution over the domain, J/kg
  double amplitude = 0.0;  // the exact solution's range, J/kg
};

// Runs `scene` with `set` and measures e against exact(x).
template <class Exact>
ConductionRun run(const std::string& scene, std::vector<std::string> set, Exact exact) {
  SourceScene s(scene, std::move(set));
  Simulation<1> sim(s.scene, s.catalog);
  ConductionRun r;
  r.summary = pecm::test::runWithoutOutput(sim);
  const auto& c = sim.cloud();
  double lo = kInfinity, hi = -kInfinity;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double want = exact(c.x()[i]);
    r.l1 += std::abs(c.e()[i] - want) * s.scene.dx;
    lo = std::min(lo, want);
    hi = std::max(hi, want);
  }
  r.l1 /= 2.0;  // the domain's length
  r.amplitude = hi - lo;
  return r;
}

// The pulse: E = 1e6 J/m^2 in a Gaussian of s0 = 0.1 about e0 = 1e5, alpha = 0.1, t = 0.05.
double pulse(double x) {
  const double s2 = 0.01 + 2.0 * 0.1 * 0.05;
  return 1.0e5 +
         1.0e6 / (kRho * std::sqrt(2.0 * std::numbers::pi * s2)) * std::exp(-x * x / (2.0 * s2));
}

}  // namespace

TEST(HeatConduction, GaussianPulseMatchesTheDiffusionSolutionAndConverges) {
  // Normalised (the default): second order, measured L1 1.27, 0.318, 0.0823 J/kg at dx = 0.02,
  // 0.01, 0.005 (amplitude 2800 J/kg). As printed (correction = "none") the lattice sum of the
  // cubic spline at h = 1.5 dx leaves the diffusivity 1.2 % low: 2.53, 1.74, 1.57.
  double previous = 0.0, printed = 0.0;
  for (double dx : {0.02, 0.01, 0.005}) {
    const std::string spacing = "discretization.dx=" + std::to_string(dx);
    const ConductionRun r = run("scenes/multiphysics/conduction-pulse.toml", {spacing}, pulse);
    EXPECT_NEAR(r.summary.endTime, 0.05, 1e-12);
    // The pair form conserves the conducted energy to round-off.
    EXPECT_LT(std::abs(r.summary.report.dERel), 1e-12) << dx;
    const ConductionRun literal =
        run("scenes/multiphysics/conduction-pulse.toml",
            {spacing, "module.heat-conduction.correction=\"none\""}, pulse);
    std::printf("dx %.3f: L1 e %.4e (printed form %.4e) of the amplitude %.4e, %ld steps\n", dx,
                r.l1, literal.l1, r.amplitude, r.summary.steps);
    if (previous > 0.0) {
      EXPECT_LT(r.l1, 0.3 * previous) << dx;
    }
    if (dx == 0.005) {
      EXPECT_GT(literal.l1, 0.8 * printed) << dx;  // the printed form stalls
    }
    previous = r.l1;
    printed = literal.l1;
  }
  EXPECT_LT(previous, 0.1);
  EXPECT_GT(printed, 10.0 * previous);
}

TEST(HeatConduction, ContactOfTwoConductivitiesMatchesTheErfSolution) {
  // k1 = 1e5, k2 = 2.5e4, rho c_v = 1e6 on both sides: b1 = 2 b2, Tc = (2 * 400 + 100) / 3.
  const double tc = 300.0, a1 = 0.1, a2 = 0.025, t = 0.05;
  auto exact = [&](double x) {
    const double T = x < 0.0 ? tc + (400.0 - tc) * std::erf(-x / (2.0 * std::sqrt(a1 * t)))
                             : tc + (100.0 - tc) * std::erf(x / (2.0 * std::sqrt(a2 * t)));
    return kCv * T;
  };
  double previous = 0.0;
  for (double dx : {0.02, 0.01, 0.005}) {
    SourceScene s("scenes/multiphysics/conduction-contact.toml",
                  {"discretization.dx=" + std::to_string(dx)});
    Simulation<1> sim(s.scene, s.catalog);
    const RunSummary r = pecm::test::runWithoutOutput(sim);
    const auto& c = sim.cloud();
    double l1 = 0.0, nearest = kInfinity, contact = 0.0, at = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      l1 += std::abs(c.e()[i] - exact(c.x()[i])) * dx / 2.0;
      if (std::abs(c.x()[i]) < nearest) {
        nearest = std::abs(c.x()[i]);
        at = c.x()[i];
        contact = c.e()[i] / kCv;
      }
    }
    EXPECT_LT(std::abs(r.report.dERel), 1e-12) << dx;
    std::printf("dx %.3f: L1 e %.4e J/kg, T next to the contact %.2f K (exact there %.2f K)\n", dx,
                l1, contact, exact(at) / kCv);
    if (previous > 0.0) {
      EXPECT_LT(l1, 0.7 * previous) << dx;
    }
    previous = l1;
  }
}

TEST(HeatConduction, ImplicitStepsFarAboveTheExplicitLimitStayAccurate) {
  // The pulse at dx = 0.0025 with c0 = 0.2: the hydrodynamic step (h / c) is far above the
  // explicit stability bound of the conduction, 0.47 h^2 / alpha (SSP-RK3 on the operator's
  // largest rate 16 alpha / (3 h^2)). The implicit part takes the hydrodynamic step; the
  // explicit run needs the conduction's own limit; both meet the exact solution alike.
  const std::vector<std::string> set = {"discretization.dx=0.0025", "matter.solid.eos.c0=0.2"};
  const ConductionRun implicitRun = run("scenes/multiphysics/conduction-pulse.toml", set, pulse);
  std::vector<std::string> explicitSet = set;
  explicitSet.push_back("module.heat-conduction.integration=\"explicit\"");
  const ConductionRun explicitRun =
      run("scenes/multiphysics/conduction-pulse.toml", explicitSet, pulse);
  const double h = 1.5 * 0.0025, alpha = 0.1, bound = 0.47 * h * h / alpha;
  const double implicitStep = 0.05 / static_cast<double>(implicitRun.summary.steps);
  std::printf(
      "implicit: %ld steps (%.3g s, %.1f x the explicit bound %.3g s), L1 %.4e, %ld "
      "GMRES iterations; explicit: %ld steps, L1 %.4e\n",
      implicitRun.summary.steps, implicitStep, implicitStep / bound, bound, implicitRun.l1,
      implicitRun.summary.linearIterations, explicitRun.summary.steps, explicitRun.l1);
  EXPECT_GT(implicitStep, 40.0 * bound);
  EXPECT_GT(explicitRun.summary.steps, 50 * implicitRun.summary.steps);
  EXPECT_LT(implicitRun.l1, 1.5 * explicitRun.l1);
  EXPECT_LT(implicitRun.l1, 0.05);
  EXPECT_NE(implicitRun.summary.integrator.find("ARKStep IMEX"), std::string::npos);
  EXPECT_NE(explicitRun.summary.integrator.find("ERKStep"), std::string::npos);
}

TEST(HeatConduction, ExplicitStabilityBoundIsTheDerivedOne) {
  // SSP-RK3 steps on the explicit rates of the pulse scene with a sawtooth (the fastest mode)
  // added to e: at 0.8 of 0.47 h^2 / alpha it decays, at 1.2 it grows.
  SourceScene s("scenes/multiphysics/conduction-pulse.toml",
                {"module.heat-conduction.integration=\"explicit\""});
  Simulation<1> sim(s.scene, s.catalog);
  const double h = 1.5 * 0.01, bound = 0.47 * h * h / 0.1;
  auto growth = [&](double dt) {
    std::vector<double> y = sim.cloud().state;
    const auto& L = sim.cloud().layout;
    for (std::size_t i = 0; i < L.n; ++i) L.e(y.data())[i] = 1.0e5 + (i % 2 ? 1.0 : -1.0);
    std::vector<double> k(y.size()), y1(y.size()), y2(y.size());
    for (int step = 0; step < 60; ++step) {
      sim.rhs(0.0, y.data(), k.data());
      for (std::size_t q = 0; q < y.size(); ++q) y1[q] = y[q] + dt * k[q];
      sim.rhs(0.0, y1.data(), k.data());
      for (std::size_t q = 0; q < y.size(); ++q) y2[q] = 0.75 * y[q] + 0.25 * (y1[q] + dt * k[q]);
      sim.rhs(0.0, y2.data(), k.data());
      for (std::size_t q = 0; q < y.size(); ++q) {
        y[q] = y[q] / 3.0 + 2.0 / 3.0 * (y2[q] + dt * k[q]);
      }
    }
    double amplitude = 0.0;
    for (std::size_t i = 0; i < L.n; ++i) {
      amplitude = std::max(amplitude, std::abs(L.e(y.data())[i] - 1.0e5));
    }
    return amplitude;
  };
  EXPECT_LT(growth(0.8 * bound), 1e-3);
  EXPECT_GT(growth(1.2 * bound), 1e3);
}

TEST(Scheduler, ExplainPrintsTheModuleGraphAndTheArkodeParts) {
  const std::string out = std::string(PECM_TEST_BINARY_DIR) + "/explain";
  const auto r = pecm::test::runPecm("run " + std::string(PECM_SOURCE_DIR) +
                                     "/scenes/multiphysics/conduction-pulse.toml --explain "
                                     "--quiet --set run.t_end=0.01 --out " +
                                     out);
  ASSERT_EQ(r.code, 0) << r.output;
  // Before the run's own lines: every module with its part, reads and writes.
  const std::size_t graph = r.output.find("module graph of");
  ASSERT_NE(graph, std::string::npos) << r.output;
  EXPECT_LT(graph, r.output.find("result:"));
  for (const char* line :
       {"eos", "explicit  density,energy -> pressure,sound-speed", "sph-hydro", "kinematics",
        "heat-conduction", "implicit  position,density,energy -> energy-rate",
        "time integration: ARKStep IMEX", "ARKStep IMEX, ARK3(2)4L[2]SA",
        // 1D at eta 1.5 with the cubic spline's support 2 h: +-1, +-2 spacings.
        "resolution: eta = h_over_dx = 1.5",
        "support 2 h: 4 neighbours on a cubic lattice (6 in"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  }
  // A scene without stiff modules stays on ERKStep and builds no conduction.
  const auto plain = pecm::test::runPecm("run " + std::string(PECM_SOURCE_DIR) +
                                         "/scenes/sod.toml --explain --quiet --out " + out);
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("heat-conduction"), std::string::npos);
  EXPECT_EQ(plain.output.find("implicit  "), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("time integration: ERKStep, table ssprk3"), std::string::npos);
}
