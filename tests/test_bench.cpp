// The benchmark scene scenes/bench/sod-1d.toml (equal-mass periodic Sod, discretization.n_left,
// [metrics] window, mean_rho) and `pecm bench`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

const char* kScene = "scenes/bench/sod-1d.toml";

}  // namespace

// N_left = 200: 200 particles on [0, 1] and 25 of the same mass on [1, 2] (no buffers on a
// periodic axis); the errors count only the particles in [0.5, 1.5], and mean_rho is the plain
// mean of |rho_i - rho_exact(x_i)| over them (recomputed here from the particles).
TEST(BenchScene, EqualMassPeriodicSodMeasuredOverItsWindow) {
  SourceScene s(kScene, {"discretization.n_left=200", "run.method=\"sph\""});
  EXPECT_NEAR(s.scene.dx, 1.0 / 200.0, 1e-15);
  Simulation<1> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  ASSERT_EQ(r.particles, 225u);
  const auto& c = sim.cloud();
  EXPECT_NEAR(c.m[0], c.m[224], 1e-15);  // equal masses
  const RiemannProblem& problem = *sim.riemannProblem();
  EXPECT_EQ(problem.lo(), 0.5);
  EXPECT_EQ(problem.hi(), 1.5);
  EXPECT_EQ(problem.interface(), 1.0);
  std::size_t inside = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double x = c.x()[i];
    if (x < 0.5 || x > 1.5) continue;
    ++inside;
    sum += std::abs(c.rho()[i] - problem.at(x, r.endTime).rho);
  }
  EXPECT_EQ(r.report.errors.count, inside);
  EXPECT_NEAR(r.report.errors.meanAbsRho, sum / static_cast<double>(inside), 1e-12);
  // Regression of sph (ssprk3 at cfl 0.5): mean_rho 1.5636e-2, L1 2.2461e-2.
  EXPECT_NEAR(r.report.errors.meanAbsRho, 1.5636e-2, 2e-4);
  EXPECT_NEAR(r.report.errors.l1[0], 2.2461e-2, 2e-4);
  // SSP-RK3 in ARKODE's ERKStep keeps 12 state-sized vectors (4 doubles per particle in 1D):
  // the 384 bytes per particle of docs/benchmarks.md, plus the table's few constants.
  const long state = 4 * static_cast<long>(r.particles);
  EXPECT_GE(r.integratorReals, 12 * state);
  EXPECT_LT(r.integratorReals, 12 * state + 200);
}

// The corrected-kernel members run the scene with the acoustic Riemann state between its two
// matters: with the mean pair state cspm's contact particles passed each other at step 586 on
// every rung (t = 0.143 at n_left 400). Measured at 400: cspm 8.36e-3, rkpm 7.85e-3, msph
// 9.59e-3 (docs/benchmarks.md); and cspm converges (4.75e-3 at 800).
TEST(BenchScene, CorrectedKernelMembersRunWithTheRiemannStateAtTheContact) {
  for (const std::string method : {"cspm", "rkpm", "msph"}) {
    const RunSummary r = pecm::test::runWithoutOutput(
        kScene, {"run.method=\"" + method + "\"", "discretization.n_left=400"});
    EXPECT_NEAR(r.endTime, 0.2, 1e-12) << method;
    EXPECT_LT(r.report.errors.meanAbsRho, 1.0e-2) << method;
  }
  const double at800 =
      pecm::test::runWithoutOutput(kScene, {"run.method=\"cspm\"", "discretization.n_left=800"})
          .report.errors.meanAbsRho;
  EXPECT_LT(at800, 5.0e-3);
  const std::string reason = [] {
    try {
      pecm::test::runWithoutOutput(
          kScene, {"run.method=\"cspm\"", "discretization.n_left=400", "cspm.pair_state=\"mean\""});
    } catch (const UnstableError& e) {
      return std::string(e.what());
    }
    return std::string("no stop");
  }();
  EXPECT_NE(reason.find("particles passed each other"), std::string::npos) << reason;
}

TEST(BenchScene, BadResolutionAndWindowAreInputErrors) {
  auto message = [](std::vector<std::string> set) {
    return pecm::test::inputError(kScene, std::move(set));
  };
  EXPECT_NE(message({"discretization.dx=0.01"}).find("either dx or n_left"), std::string::npos);
  EXPECT_NE(message({"discretization.n_left=0"}).find("n_left: must be >= 1"), std::string::npos);
  const std::string outside = message({"metrics.window=[-0.5, 1.5]"});
  EXPECT_NE(outside.find("metrics.window"), std::string::npos) << outside;
  EXPECT_NE(outside.find("inside the initial domain"), std::string::npos) << outside;
}

// pecm bench: one row per rung with the child run's numbers, errors falling with resolution;
// an unknown integrator is found before anything runs.
TEST(BenchCommand, OneRowPerRungAndNothingRunOnBadInput) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "bench_test";
  fs::remove_all(dir);
  const std::string pecm = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm bench ";
  const std::string scene = std::string(PECM_SOURCE_DIR) + "/" + kScene;
  ASSERT_EQ(WEXITSTATUS(std::system((pecm + scene + " --methods sph --integrators ssprk3-cfl " +
                                     "--ladder discretization.n_left=100,200 --repeat 1 --out " +
                                     dir.string() + " >/dev/null 2>&1")
                                        .c_str())),
            0);
  std::ifstream csv(dir / "sod-1d-bench.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("scene,method,integrator,ladder_key,ladder_value,status,particles,", 0),
            0u);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][5], "completed");
  EXPECT_EQ(rows[0][6], "113");  // 100 + 13 (12.5 spacings on [1, 2], rounded)
  EXPECT_EQ(rows[1][6], "225");
  const double coarse = std::stod(rows[0][14]), fine = std::stod(rows[1][14]);  // mean_rho
  EXPECT_NEAR(fine, 1.5636e-2, 2e-4);
  EXPECT_GT(coarse, 1.4 * fine);
  EXPECT_GT(std::stod(rows[1][9]), 0.0);   // median wall time
  EXPECT_GT(std::stod(rows[1][12]), 1.0);  // peak RSS, MB
  // --variant rungs appended to the same table under a --tag: the no-heat run differs from the
  // scene.
  ASSERT_EQ(WEXITSTATUS(std::system(
                (pecm + scene +
                 " --methods sph --repeat 1 --append --tag t --set discretization.n_left=100 " +
                 "--variant scene: --variant \"no-heat:matter.left.factors.g1=0;" +
                 "matter.left.factors.g2=0;matter.right.factors.g1=0;matter.right.factors.g2=0\" " +
                 "--out " + dir.string() + " >/dev/null 2>&1")
                    .c_str())),
            0);
  std::ifstream appended(dir / "sod-1d-bench.csv");
  std::vector<std::vector<std::string>> all;
  std::getline(appended, line);  // header
  while (std::getline(appended, line)) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    all.push_back(cells);
  }
  ASSERT_EQ(all.size(), 4u);  // the two ladder rows, then the two variants
  EXPECT_EQ(all[0][1], "sph");
  EXPECT_EQ(all[2][1], "sph/t");  // --tag
  EXPECT_EQ(all[2][3], "variant");
  EXPECT_EQ(all[2][4], "scene");
  EXPECT_EQ(all[3][4], "no-heat");
  EXPECT_EQ(all[3][6], "113");
  EXPECT_EQ(all[2][14], all[0][14]);  // the scene at n_left = 100: the first rung's mean_rho
  EXPECT_NE(all[3][14], all[2][14]);
  const fs::path bad = fs::path(PECM_TEST_BINARY_DIR) / "bench_bad";
  fs::remove_all(bad);
  EXPECT_EQ(WEXITSTATUS(std::system((pecm + scene + " --methods sph --integrators nosuch --out " +
                                     bad.string() + " >/dev/null 2>&1")
                                        .c_str())),
            2);
  EXPECT_FALSE(fs::exists(bad));
}

// apps/bench_doc.py (make bench): a block of the doc is replaced by its table, bytes per particle
// = peak RSS / particles; the text around it is kept; an unknown block is an error.
TEST(BenchDoc, FillsTheDocsBlocksFromTheResults) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "bench_doc_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "results" / "memory");
  const std::string header =
      "scene,method,integrator,ladder_key,ladder_value,status,particles,steps,rhs_evals,"
      "wall_median_s,wall_min_s,repeats,peak_rss_mb,L1_rho,mean_rho,message\n";
  std::ofstream(dir / "results" / "memory" / "memory-1d-bench.csv")
      << header << "\"memory-1d\",sph,scene,,,completed,1000000,4,13,4.2,4.2,1,550.0,,,\"\"\n";
  std::ofstream(dir / "results" / "memory" / "memory-3d-bench.csv")
      << header << "\"memory-3d\",sph,scene,,,completed,1000000,2,7,37,37,1,1915.0,,,\"\"\n";
  std::ofstream(dir / "doc.md") << "before\n<!-- bench:memory -->\nold\n<!-- /bench -->\nafter\n";
  const std::string script = "/usr/bin/python3 " + std::string(PECM_SOURCE_DIR) +
                             "/apps/bench_doc.py " + (dir / "results").string() + " ";
  ASSERT_EQ(WEXITSTATUS(std::system(
                (script + (dir / "doc.md").string() + " " + dir.string() + " >/dev/null").c_str())),
            0);
  std::ifstream in(dir / "doc.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc.rfind("before\n<!-- bench:memory -->\n| scene |", 0), 0u) << doc;
  EXPECT_NE(doc.find("| memory-1d | sph | 1000000 | 550 | 577 | 400 |"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| memory-3d | sph | 1000000 | 1915 | 2008 | 2048 |"), std::string::npos);
  EXPECT_EQ(doc.find("old"), std::string::npos);
  EXPECT_NE(doc.find("<!-- /bench -->\nafter\n"), std::string::npos);
  std::ofstream(dir / "bad.md") << "<!-- bench:nosuch -->\n<!-- /bench -->\n";
  EXPECT_NE(
      WEXITSTATUS(std::system(
          (script + (dir / "bad.md").string() + " " + dir.string() + " 2>/dev/null").c_str())),
      0);
}
