// Riemann problems of the shipped scenes (star states as regressions, checked independently by
// tests/reference/riemann_star_states.py), the error metrics on synthetic particle sets whose
// error is known, `pecm exact`, and the accuracy of standard SPH on Sod.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/diagnostics/ErrorMetrics.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

struct Loaded : test::SourceScene {
  std::unique_ptr<Simulation<1>> simulation;
  explicit Loaded(const std::string& file, std::vector<std::string> overrides = {})
      : SourceScene(file, std::move(overrides)),
        simulation(std::make_unique<Simulation<1>>(scene, catalog)) {}
  const RiemannProblem& problem() const { return *simulation->riemannProblem(); }
};

// A 1D particle set at time t that starts as the exact solution of `problem` at positions x,
// each particle of volume V.
struct Particles {
  std::vector<double> x, v, rho, p, e, m, c, h;
  std::vector<std::int32_t> matter;
  std::vector<std::int64_t> id;
  double t;
  Particles(const RiemannProblem& problem, const std::vector<double>& positions, double time,
            double V)
      : x(positions), t(time) {
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
      const FluidState q = problem.at(x[i], t);
      rho.push_back(q.rho);
      v.push_back(q.u);
      p.push_back(q.p);
      e.push_back(q.e);
      m.push_back(q.rho * V);
      matter.push_back(x[i] < problem.interface() + t * problem.solver().uStar() ? 0 : 1);
      id.push_back(static_cast<std::int64_t>(i));
    }
    c.assign(n, 1.0);
    h.assign(n, 1.0);
  }
  io::SnapshotView view() const {
    return {t,        0,        x.size(), x.data(),      v.data(),  rho.data(), e.data(), p.data(),
            c.data(), h.data(), m.data(), matter.data(), id.data(), "complete", {}};
  }
};

struct StarCase {
  const char* scene;
  bool leftShock, rightShock;
  double pStar, uStar, rhoStarL, rhoStarR;
};

}  // namespace

TEST(SceneRiemann, StarStatesOfSodAndThePaperExamples) {
  using W = ExactRiemannSolver::Wave;
  const StarCase cases[] = {
      {"scenes/sod.toml", false, true, 3.031301781e-01, 9.274526201e-01, 4.263194282e-01,
       2.655737117e-01},
      {"scenes/paper/ex4.toml", true, false, 2.249352081e+10, -5.855261268e+02, 2.072554930e+04,
       2.313151146e+03},
      {"scenes/paper/ex4-ideal.toml", true, false, 2.570826401e+10, -6.372193923e+02,
       2.096569092e+04, 2.228598611e+03},
      {"scenes/paper/ex5.toml", true, false, 7.213479105e+05, -4.313840035e+02, 2.652926175e+00,
       1.371152800e+04},
      {"scenes/paper/ex5-ideal.toml", true, false, 3.436861414e+06, -1.220582483e+03,
       4.964319944e+00, 2.781678687e+03},
      // Examples 1-3 (g = 3): p* = p (1 - dv / 12000)^3, rho* = rho (1 - dv / 12000).
      {"scenes/paper/ex1.toml", false, false, 3.6e9, 0.0, 1200.0, 1200.0},
  };
  for (const StarCase& c : cases) {
    SCOPED_TRACE(c.scene);
    Loaded l(c.scene);
    const ExactRiemannSolver& s = l.problem().solver();
    EXPECT_EQ(s.left().wave, c.leftShock ? W::Shock : W::Rarefaction);
    EXPECT_EQ(s.right().wave, c.rightShock ? W::Shock : W::Rarefaction);
    EXPECT_FALSE(s.cavity());
    EXPECT_NEAR(s.pStar(), c.pStar, 1e-8 * c.pStar);
    EXPECT_NEAR(s.uStar(), c.uStar, 1e-8 * std::abs(c.uStar) + 1e-9);
    EXPECT_NEAR(s.left().star.rho, c.rhoStarL, 1e-8 * c.rhoStarL);
    EXPECT_NEAR(s.right().star.rho, c.rhoStarR, 1e-8 * c.rhoStarR);
  }
  // Example 2 sits at the vacuum threshold, example 3 opens a cavity |x| < 3000 t.
  Loaded ex2("scenes/paper/ex2.toml");
  EXPECT_LT(ex2.problem().solver().pStar(), 1e-12 * 2.88e10);
  Loaded ex3("scenes/paper/ex3.toml");
  EXPECT_TRUE(ex3.problem().solver().cavity());
  EXPECT_NEAR(ex3.problem().solver().right().star.u, 3000.0, 1e-6);
  EXPECT_EQ(ex3.problem().at(0.0, 5e-5).rho, 0.0);
  // Without a cavity the contact itself is the star state (the two sides' u* differ by
  // round-off: x = 0 of example 1 once sampled as a cavity).
  Loaded ex1("scenes/paper/ex1.toml");
  EXPECT_NEAR(ex1.problem().at(0.0, 5e-5).rho, 1200.0, 1e-6);
  // All waves stay inside [-1, 1] until 66.7 us (ex3), after t_end = 50 us.
  EXPECT_NEAR(ex3.problem().validUntil(), 1.0 / 15000.0, 1e-12);
}

TEST(ErrorMetrics, KnownPerturbationsGiveKnownErrors) {
  Loaded l("scenes/sod.toml");
  const RiemannProblem& problem = l.problem();
  // Synthetic particles on [0, 1] at t = 0.2: the exact state plus a known perturbation.
  const int n = 1000;
  const double t = 0.2;
  std::vector<double> positions(n);
  for (int i = 0; i < n; ++i) positions[i] = (i + 0.5) / n;
  Particles q(problem, positions, t, 1e-3);
  for (int i = 0; i < n; ++i) {
    q.v[i] += i % 2 ? 0.01 : -0.01;  // |du| = 0.01 everywhere
    q.p[i] *= 1.1;                   // 10 % in p
  }
  auto& x = q.x;
  const io::SnapshotView s = q.view();
  const RiemannErrors r = riemannErrors(problem, s, 1);
  EXPECT_EQ(r.count, static_cast<std::size_t>(n));
  EXPECT_NEAR(r.l1[0], 0.0, 1e-15);
  EXPECT_NEAR(r.l1[1], 0.01, 1e-14);
  EXPECT_NEAR(r.l1[3], 0.0, 1e-15);
  double pMean = 0.0;
  for (int i = 0; i < n; ++i) pMean += 0.1 * problem.at(x[i], t).p / n;
  EXPECT_NEAR(r.l1[2], pMean, 1e-14);
  EXPECT_NEAR(r.l1n[2], pMean / (1.0 - 0.1), 1e-14);  // exact p ranges over [0.1, 1]
  // A particle outside the domain does not count.
  x[0] = -0.5;
  EXPECT_EQ(riemannErrors(problem, s, 1).count, static_cast<std::size_t>(n - 1));
  x[0] = 0.0005;

  // Interface gap: the pair straddling the interface, at one spacing V, then at 1.5 V.
  int last = 0;
  while (q.matter[last + 1] == 0) ++last;
  EXPECT_NEAR(interfaceGap(s, 1, 0, 1), 1.0, 1e-9);
  x[last + 1] += 0.5e-3;
  EXPECT_NEAR(interfaceGap(s, 1, 0, 1), 1.5, 1e-9);
  EXPECT_TRUE(std::isnan(interfaceGap(s, 1, 0, 7)));
  // Sod has a shock: no overheating metric.
  EXPECT_TRUE(std::isnan(centerOverheat(problem, s, 1, x.data(), 1e-3)));
}

TEST(ErrorMetrics, CenterOverheatOfADoubleRarefaction) {
  Loaded l("scenes/paper/ex1.toml");
  const RiemannProblem& problem = l.problem();
  const int n = 401;
  const double t = 5e-5, dx = 5e-4;
  std::vector<double> x0(n);
  for (int i = 0; i < n; ++i) x0[i] = (i - 200) * dx;
  // Near the centre the exact flow is at rest: the particles are where they started.
  Particles q(problem, x0, t, dx);
  for (int i = 0; i < n; ++i) {
    q.matter[i] = x0[i] < 0 ? 0 : 1;
    if (std::abs(i - 200) <= 3) q.e[i] += 0.25 * 6.0e6;  // overheated by e0 / 4
  }
  auto& e = q.e;
  const io::SnapshotView s = q.view();
  EXPECT_NEAR(centerOverheat(problem, s, 1, x0.data(), dx), 0.25, 1e-12);
  e[200] += 0.5 * 6.0e6;
  EXPECT_NEAR(centerOverheat(problem, s, 1, x0.data(), dx), 0.75, 1e-12);
}

TEST(ExactCommand, WritesTheSampledSolution) {
  const std::string out = std::string(PECM_TEST_BINARY_DIR) + "/exact_sod.csv";
  const std::string cmd = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm exact " + PECM_SOURCE_DIR +
                          "/scenes/sod.toml --t 0.2 --n 101 --out " + out + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) text += buf;
  EXPECT_EQ(pclose(pipe), 0) << text;
  EXPECT_NE(text.find("wave pattern: rarefaction | contact | shock"), std::string::npos) << text;
  std::ifstream csv(out);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x,rho,u,p,e");
  int rows = 0;
  double x, rho, u, p, e;
  char comma;
  while (csv >> x >> comma >> rho >> comma >> u >> comma >> p >> comma >> e) {
    ++rows;
    if (std::abs(x - 0.75) < 1e-12) {  // between contact (0.685) and shock (0.850)
      EXPECT_NEAR(rho, 0.2655737117, 1e-9);
      EXPECT_NEAR(p, 0.3031301781, 1e-9);
      EXPECT_NEAR(u, 0.9274526201, 1e-9);
    }
  }
  EXPECT_EQ(rows, 101);
  // Missing --t is bad input.
  const std::string bad = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm exact " + PECM_SOURCE_DIR +
                          "/scenes/sod.toml --out " + out + " >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
}

// pecm compare: one row per method in the CSV, whose errors are those of `pecm run` (the same
// run); a bad method name is found before anything runs or is written.
TEST(CompareCommand, OneRowPerMethodAndNothingWrittenOnBadInput) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "compare_test";
  fs::remove_all(dir);
  const std::string pecm = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm ";
  const std::string scene = std::string(PECM_SOURCE_DIR) + "/scenes/sod.toml";
  const std::string set = " --set discretization.dx=0.01 ";
  ASSERT_EQ(WEXITSTATUS(std::system((pecm + "compare " + scene + " --methods sph,crksph" + set +
                                     "--out " + dir.string() + " >/dev/null 2>&1")
                                        .c_str())),
            0);
  std::ifstream csv(dir / "sod-compare.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("method,status,end_time,L1_rho,", 0), 0u) << header;
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("sph,completed,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("crksph,completed,", 0), 0u) << rows[1];
  EXPECT_TRUE(fs::exists(dir / "sod-compare.md"));
  EXPECT_TRUE(fs::exists(dir / "sod-sph.h5"));
  EXPECT_TRUE(fs::exists(dir / "sod-crksph.h5"));
  // The CSV's L1 rho of sph is the one `pecm run` reports.
  Loaded l("scenes/sod.toml", {"discretization.dx=0.01"});
  RunOptions options;
  options.writeOutput = false;
  const double l1 = l.simulation->run(options).report.errors.l1[0];
  const double fromCsv = std::stod(rows[0].substr(rows[0].find(',', 14) + 1));
  EXPECT_NEAR(fromCsv, l1, 1e-6 * l1);
  const fs::path bad = fs::path(PECM_TEST_BINARY_DIR) / "compare_bad";
  fs::remove_all(bad);
  EXPECT_EQ(WEXITSTATUS(std::system((pecm + "compare " + scene + " --methods sph,nosuch" + set +
                                     "--out " + bad.string() + " >/dev/null 2>&1")
                                        .c_str())),
            2);
  EXPECT_FALSE(fs::exists(bad));
}

TEST(SodAccuracy, DensityScaledSmoothingBeatsFixedSmoothing) {
  // Standard SPH on scenes/sod.toml (equal spacing, dx = 1/400) against the exact solution.
  // With h fixed, the rarefied left state keeps h = 1.5 dx while its spacing grows to 2 dx
  // (h / spacing 0.74): the contact then holds a pressure jump and the star state is wrong.
  auto l1 = [](const char* smoothing, const char* density = "continuity") {
    Loaded l("scenes/sod.toml", {std::string("discretization.smoothing=\"") + smoothing + "\"",
                                 std::string("discretization.density=\"") + density + "\""});
    RunOptions options;
    options.writeOutput = false;
    return l.simulation->run(options).report;
  };
  const ErrorReport fixed = l1("fixed");
  const ErrorReport scaled = l1("density");
  EXPECT_LT(scaled.errors.l1[0], 7e-3);                      // measured 5.6e-3
  EXPECT_LT(scaled.errors.l1[2], 7e-3);                      // measured 6.1e-3
  EXPECT_GT(fixed.errors.l1[0], 3.0 * scaled.errors.l1[0]);  // measured 3.1e-2
  EXPECT_LT(std::abs(scaled.dERel), 1e-6);
  // Density by summation with density-scaled h: measured 4.7e-3.
  EXPECT_LT(l1("density", "summation").errors.l1[0], 6e-3);
}
