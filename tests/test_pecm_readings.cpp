// PECM's readings beyond the paper's equations (docs/methods.md, "PECM term by term"): the
// antisymmetric momentum conserves momentum to round-off and, with the compatible energy,
// total energy to the integrator's error, where the printed equations gain energy; the
// readings' Sod errors at small N; the option checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

// The literal reading, and on it the antisymmetric momentum with the compatible energy.
const std::string kLiteral = "pecm.reading=\"literal\"";
const std::vector<std::string> kCompatible = {kLiteral, "pecm.momentum=\"antisymmetric\"",
                                              "pecm.energy=\"compatible\""};

// test::kPeriodicSod at dx = 0.01 on pecm, h from the density.
RunSummary runPeriodic(std::vector<std::string> set) {
  set.insert(set.begin(), {"run.method=\"pecm\"", "discretization.dx=0.01",
                           "discretization.smoothing=\"density\""});
  test::TextScene s(test::kPeriodicSod, set);
  Simulation<1> sim(s.scene, s.catalog);
  return test::runWithoutOutput(sim);
}

double energyDrift(const RunSummary& r) {
  return std::abs(r.final.total - r.initial.total) / r.initial.total;
}

double momentumDrift(const RunSummary& r) {
  return std::abs(r.final.momentum[0] - r.initial.momentum[0]) / r.momentumScale;
}

}  // namespace

TEST(PecmReadings, CompatibleEnergyConservesOnPeriodicSod) {
  // The printed equations gain energy; the antisymmetric momentum with the compatible energy
  // keeps momentum to round-off and energy to SSP-RK3's error, which falls at about its order
  // as the step halves (measured at cfl 0.4, 0.2, 0.1: order 1 2.6e-6, 2.4e-7, 2.6e-8; order 2
  // 3.2e-5, 1.4e-6, 1.1e-7).
  const RunSummary printed = runPeriodic({kLiteral});
  EXPECT_GT(energyDrift(printed), 1e-3);
  // The energy-weighted split and the gradient within a matter: 2.9e-5 and 1.8e-6.
  const std::vector<std::vector<std::string>> readings = {
      {"pecm.order=1"},
      {"pecm.order=2"},
      {"pecm.work_split=\"energy-weighted\"", "pecm.gradient=\"full-within\""},
      {"pecm.reading=\"compatible\""}};
  for (const auto& reading : readings) {
    SCOPED_TRACE(reading.front());
    auto set = kCompatible;
    set.insert(set.end(), reading.begin(), reading.end());
    auto coarse = set, fine = set;
    coarse.push_back("integrator.cfl=0.4");
    fine.push_back("integrator.cfl=0.2");
    const RunSummary a = runPeriodic(coarse), b = runPeriodic(fine);
    ASSERT_NEAR(a.endTime, 0.05, 1e-12);
    EXPECT_GT(a.momentumScale, 0.01);
    EXPECT_LT(momentumDrift(a), 1e-12);
    EXPECT_LT(energyDrift(a), 5e-5);
    EXPECT_LT(energyDrift(b), 2e-6);
    EXPECT_GT(energyDrift(a) / energyDrift(b), 6.0);
  }
}

TEST(PecmReadings, SodErrorsOfTheReadingsAtSmallN) {
  // scenes/sod.toml at N = 100 (dx = 0.01), L1 rho at t = 0.2 (docs/methods.md's table):
  // printed 3.14e-2, compatible 2.15e-2, compatible at order 1 with the full gradient 1.55e-2.
  auto l1 = [](std::vector<std::string> set) {
    set.push_back("discretization.dx=0.01");
    set.push_back("run.method=\"pecm\"");
    test::SourceScene s("scenes/sod.toml", set);
    Simulation<1> sim(s.scene, s.catalog);
    return test::runWithoutOutput(sim).report.errors.l1[0];
  };
  EXPECT_NEAR(l1({kLiteral}), 3.139e-2, 3e-4);
  EXPECT_NEAR(l1(kCompatible), 2.145e-2, 2e-4);
  auto best = kCompatible;
  best.push_back("pecm.order=1");
  best.push_back("pecm.gradient=\"full\"");
  EXPECT_NEAR(l1(best), 1.554e-2, 2e-4);
  // The interface-keeping reading: the full gradient within a matter, H only in compression,
  // the energy-weighted split.
  auto within = kCompatible;
  for (const char* o : {"pecm.gradient=\"full-within\"", "pecm.work_split=\"energy-weighted\"",
                        "matter.0.factors.g1=0", "matter.1.factors.g1=0"}) {
    within.push_back(o);
  }
  EXPECT_NEAR(l1(within), 2.005e-2, 2e-4);
  // And without the velocity adjustment (delta = 0): order 0.98 from N = 400 to 1600.
  within.push_back("matter.0.factors.delta=0");
  within.push_back("matter.1.factors.delta=0");
  EXPECT_NEAR(l1(within), 1.385e-2, 2e-4);
  // The corrections kept through each step's stages: another answer (3.1360e-2 against
  // 3.1394e-2), within 1 % of it.
  const double perStep = l1({kLiteral, "pecm.corrections=\"per-step\""});
  EXPECT_NE(perStep, l1({kLiteral}));
  EXPECT_NEAR(perStep, 3.136e-2, 3e-4);
}

TEST(PecmReadings, IncompatibleOptionsAreRefused) {
  auto message = [](std::vector<std::string> set) {
    try {
      runPeriodic(set);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({kLiteral, "pecm.energy=\"compatible\""}).find("momentum = \"antisymmetric\""),
            std::string::npos);
  EXPECT_NE(message({"pecm.momentum=\"antisymmetric\"", "pecm.pressure=\"difference\""})
                .find("cancel to first order"),
            std::string::npos);
  EXPECT_NE(message({"pecm.momentum=\"antisymmetric\"", "pecm.energy=\"compatible\"",
                     "pecm.heat_gradient=\"rkpm\""})
                .find("not antisymmetric"),
            std::string::npos);
}

// pecm's default is the compatible reading: the same bits as its options spelt out; pecm-literal
// is pecm with reading = "literal".
TEST(PecmReadings, TheDefaultIsTheCompatibleReading) {
  auto l1 = [](const std::string& method, std::vector<std::string> set) {
    set.push_back("discretization.dx=0.01");
    set.push_back("run.method=\"" + method + "\"");
    test::SourceScene s("scenes/sod.toml", set);
    Simulation<1> sim(s.scene, s.catalog);
    return test::runWithoutOutput(sim).report.errors.l1[0];
  };
  const double byDefault = l1("pecm", {});
  EXPECT_EQ(byDefault,
            l1("pecm", {"pecm.momentum=\"antisymmetric\"", "pecm.energy=\"compatible\"",
                        "pecm.work_split=\"energy-weighted\"", "pecm.gradient=\"full-within\"",
                        "pecm.adjust_switch=\"approach\"", "pecm.heat_switch=\"convergence\""}));
  EXPECT_NEAR(byDefault, 1.4842e-2, 1.5e-4);  // docs/methods.md: order 0.9 to N = 3200
  EXPECT_EQ(l1("pecm-literal", {}), l1("pecm", {kLiteral}));
  // heat_switch = "convergence" is g1 = 0: the same bits.
  EXPECT_EQ(byDefault, l1("pecm", {"pecm.heat_switch=\"always\"", "matter.0.factors.g1=0",
                                   "matter.1.factors.g1=0"}));
  // The switches' other settings, each another answer (measured at N = 100): Phi on every pair
  // 2.005e-2, between matters only 2.254e-2, between matters always and within on approach
  // 2.329e-2; H on approach only 1.518e-2; the limited viscosity 1.359e-2.
  EXPECT_NEAR(l1("pecm", {"pecm.adjust_switch=\"always\""}), 2.005e-2, 2e-4);
  EXPECT_NEAR(l1("pecm", {"pecm.adjust_switch=\"interface\""}), 2.254e-2, 2e-4);
  EXPECT_NEAR(l1("pecm", {"pecm.adjust_switch=\"approach-within\""}), 2.329e-2, 2e-4);
  EXPECT_NEAR(l1("pecm", {"pecm.heat_switch=\"approach\""}), 1.518e-2, 1.5e-4);
  EXPECT_NEAR(l1("pecm", {"pecm.viscosity=\"limited\""}), 1.359e-2, 1.5e-4);
}

// The compatible reading's conservation on periodic Sod with its switches, the limited
// viscosity, and Phi's energy without the exchange or as each side's p dV: momentum to
// round-off, energy to SSP-RK3's error (it falls with the step).
TEST(PecmReadings, TheSwitchedReadingsConserve) {
  for (const char* option :
       {"pecm.viscosity=\"mean\"", "pecm.viscosity=\"limited\"", "pecm.heat_switch=\"approach\"",
        "pecm.adjust_work=\"none\"", "pecm.adjust_work=\"isentropic\""}) {
    SCOPED_TRACE(option);
    const RunSummary a = runPeriodic({option, "integrator.cfl=0.4"});
    const RunSummary b = runPeriodic({option, "integrator.cfl=0.2"});
    ASSERT_NEAR(a.endTime, 0.05, 1e-12);
    EXPECT_LT(momentumDrift(a), 1e-12);
    EXPECT_LT(energyDrift(a), 5e-5);
    EXPECT_GT(energyDrift(a) / energyDrift(b), 6.0);
  }
}

TEST(PecmReadings, PecmConsistentHasNoCompatibleReading) {
  try {
    runPeriodic({"run.method=\"pecm-consistent\"", "pecm-consistent.reading=\"compatible\""});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reading"), std::string::npos) << e.what();
  }
}
