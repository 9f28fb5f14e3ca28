// Distributed runs (docs/distributed.md): `mpirun -n R pecm run SCENE` writes the file the
// one-rank run writes, bit for bit, on 1, 2 and 3 ranks ("cfl" steps: neighbour sums in the
// serial order, minima exact), with the same conservation sums; a rank that stops stops all,
// with one message and a valid file; what runs on one rank only is refused. Label `mpi`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "framework/io/Hdf5Reader.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SameFields.hpp"

namespace fs = std::filesystem;
using pecm::test::CommandResult;
using pecm::test::expectSameFields;
using pecm::test::runPecm;
using pecm::test::runShell;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "distributed" / name;
  fs::remove_all(dir);
  return dir;
}

// pecm on R ranks (one thread each; as root, oversubscribed past the cores).
CommandResult runRanks(int ranks, const std::string& args) {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  setenv("OMP_WAIT_POLICY", "passive", 1);
  return runShell("mpirun -n " + std::to_string(ranks) +
                  " --oversubscribe --bind-to none -x OMP_NUM_THREADS=1 " +
                  std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm " + args);
}

void expectSameFile(const fs::path& a, const fs::path& b) {
  const pecm::io::Hdf5Reader ra(a), rb(b);
  ASSERT_EQ(ra.snapshots().size(), rb.snapshots().size()) << b;
  for (std::size_t k = 0; k < ra.snapshots().size(); ++k) {
    expectSameFields(ra.read(k), rb.read(k), b.string() + " snapshot " + std::to_string(k));
    EXPECT_EQ(ra.read(k).c, rb.read(k).c) << b << " snapshot " << k << ": c";
    EXPECT_EQ(ra.read(k).m, rb.read(k).m) << b << " snapshot " << k << ": m";
  }
  // The conservation sums: rank 0 adds the gathered particles in the serial order.
  const auto ha = ra.history(), hb = rb.history();
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t k = 0; k < ha.size(); ++k) {
    EXPECT_EQ(ha[k].mass, hb[k].mass) << b << " history row " << k;
    EXPECT_EQ(ha[k].momentum, hb[k].momentum) << b << " history row " << k;
    EXPECT_EQ(ha[k].total, hb[k].total) << b << " history row " << k;
  }
}

// (method, scene, overrides that keep it short)
using Case = std::tuple<std::string, std::string, std::string>;

class SameFile : public ::testing::TestWithParam<Case> {};

TEST_P(SameFile, OnOneTwoAndThreeRanks) {
  const auto& [method, scene, set] = GetParam();
  const std::string stem = fs::path(scene).stem().string();
  const std::string name =
      method + "-" + fs::path(scene).parent_path().filename().string() + "-" + stem;
  const std::string args = "run " + std::string(PECM_SOURCE_DIR) + "/scenes/" + scene +
                           " --method " + method + " --quiet " + set + " --out ";
  const fs::path serial = freshDir(name + "-serial");
  const CommandResult one = runPecm(args + serial.string());
  ASSERT_EQ(one.code, 0) << one.output;
  for (int ranks : {1, 2, 3}) {
    const fs::path dir = freshDir(name + "-" + std::to_string(ranks));
    const CommandResult r = runRanks(ranks, args + dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    // The result line is rank 0's alone.
    EXPECT_EQ(r.output.find("result:"), r.output.rfind("result:")) << r.output;
    expectSameFile(serial / (stem + ".h5"), dir / (stem + ".h5"));
  }
}

const std::string kSedov = "--set discretization.dx=0.02 --set run.t_end=0.1";
const std::string kPlate = "--set discretization.dx=1.0e-2 --set run.t_end=2.0e-5";
// Individual time steps: the limiter and the wake-up read the remote ghosts' bins.
const std::string kBins =
    "--set integrator.type=\\\"leapfrog-bins\\\" --set integrator.step=\\\"cfl\\\"";

INSTANTIATE_TEST_SUITE_P(
    Distributed, SameFile,
    ::testing::Values(Case{"sph", "paper/ex4.toml", ""}, Case{"pecm", "paper/ex4.toml", ""},
                      Case{"crksph", "paper/ex4.toml", ""}, Case{"sph", "2d/sedov.toml", kSedov},
                      Case{"pecm", "2d/sedov.toml", kSedov},
                      Case{"crksph", "2d/sedov.toml", kSedov},
                      Case{"sph", "2d/detonation-plate.toml", kPlate},
                      Case{"pecm", "2d/detonation-plate.toml", kPlate},
                      Case{"crksph", "2d/detonation-plate.toml", kPlate},
                      // ex3's vacuum opening: particles leave at high speed.
                      Case{"sph", "paper/ex3.toml", ""},
                      // Program burn: particles change matter and the cloud is regrouped.
                      Case{"sph", "multiphysics/detonation-tnt.toml", ""},
                      Case{"pecm", "multiphysics/explosive-plate.toml", "--set run.t_end=1e-5"},
                      // Individual time steps (walls; a periodic axis): the hot core's particles
                      // wake their neighbours on other ranks.
                      Case{"sph-gradh", "bench/sedov-3d.toml",
                           "--set discretization.dx=0.1 --set matter.0.hot_spot.radius=0.1 "
                           "--set run.t_end=0.1 --set output.every=0.05"},
                      Case{"sph-gradh", "2d/sedov.toml", kSedov + " " + kBins},
                      Case{"sph-gradh", "2d/sod-planar.toml",
                           "--set discretization.dx=0.005 --set run.t_end=0.1 " + kBins}),
    [](const auto& param) {
      std::string n = std::get<0>(param.param) + "_" + std::get<1>(param.param);
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return n;
    });

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// [run] rebalance: at snapshots the ranks partition the particles again, weighted by their
// neighbours (1: whenever one rank has more work than the mean, here every snapshot); the run
// stays the one-rank run bit for bit, and the result line counts the new partitions.
TEST(Distributed, ARebalancedRunIsTheOneRankRun) {
  const std::string args = "run " + std::string(PECM_SOURCE_DIR) +
                           "/scenes/2d/sedov.toml --method sph --quiet " + kSedov +
                           " --set output.every=0.025 --set run.rebalance=1.0 --out ";
  const fs::path one = freshDir("rebalance-1"), two = freshDir("rebalance-2");
  ASSERT_EQ(runPecm(args + one.string()).code, 0);
  const CommandResult r = runRanks(2, args + two.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::size_t at = r.output.find(" rebalances=");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GE(std::stol(r.output.substr(at + 12)), 1) << r.output;
  expectSameFile(one / "sedov.h5", two / "sedov.h5");
  const CommandResult bad = runPecm("check " + std::string(PECM_SOURCE_DIR) +
                                    "/scenes/2d/sedov.toml --set run.rebalance=0.5");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("run.rebalance: must be 0 (never) or >= 1"), std::string::npos)
      << bad.output;
}

// The parallel HDF5 file (every rank writes its block of ids) read by h5py
// (apps/compare_outputs.py): every group, dataset and attribute of the one-rank file, bit for
// bit, and the same XDMF index. ex4 on 3 ranks (1D: the XDMF zeros, the interface gaps and the
// Riemann errors in /errors), the 2D plate on 2. The script finds a difference where there is
// one (a shorter run).
TEST(Distributed, H5pyReadsTheParallelFileAsTheOneRankFile) {
  if (runShell("/usr/bin/python3 -c 'import h5py'").code != 0) {
    GTEST_SKIP() << "python3-h5py is not installed";
  }
  const std::string compare =
      "/usr/bin/python3 " + std::string(PECM_SOURCE_DIR) + "/apps/compare_outputs.py ";
  const std::vector<std::tuple<std::string, std::string, int>> cases = {
      {"paper/ex4.toml", "--method pecm --set discretization.dx=1e-3", 3},
      {"2d/detonation-plate.toml", "--method sph " + kPlate, 2}};
  fs::path ex4;  // the one-rank file of ex4
  for (const auto& [scene, set, ranks] : cases) {
    const std::string stem = fs::path(scene).stem().string();
    const std::string args =
        "run " + std::string(PECM_SOURCE_DIR) + "/scenes/" + scene + " --quiet " + set + " --out ";
    const fs::path one = freshDir("h5py-" + stem + "-1"), many = freshDir("h5py-" + stem + "-R");
    ASSERT_EQ(runPecm(args + one.string()).code, 0);
    ASSERT_EQ(runRanks(ranks, args + many.string()).code, 0);
    const CommandResult r = runShell(compare + (one / (stem + ".h5")).string() + " " +
                                     (many / (stem + ".h5")).string());
    EXPECT_EQ(r.code, 0) << scene << ": " << r.output;
    EXPECT_NE(r.output.find("same"), std::string::npos) << r.output;
    EXPECT_EQ(fileText(one / (stem + ".xdmf")), fileText(many / (stem + ".xdmf"))) << scene;
    if (stem == "ex4") ex4 = one / "ex4.h5";
  }
  const fs::path shorter = freshDir("h5py-ex4-shorter");
  ASSERT_EQ(runRanks(2, "run " + std::string(PECM_SOURCE_DIR) +
                            "/scenes/paper/ex4.toml --quiet --method pecm --set "
                            "discretization.dx=1e-3 --set run.t_end=4e-5 --out " +
                            shorter.string())
                .code,
            0);
  const CommandResult r = runShell(compare + ex4.string() + " " + (shorter / "ex4.h5").string());
  EXPECT_EQ(r.code, 1) << r.output;
}

// A restart on any rank count: every rank reads the whole snapshot, takes its particles' rows and
// the ranks partition the snapshot anew. Half written on 2 ranks and continued on 1 and on 3,
// half written on 1 and continued on 2 (in place: the restart file is the output) all give the
// uninterrupted one-rank file, bit for bit ("cfl" steps).
TEST(Distributed, ARestartContinuesOnAnyRankCount) {
  const std::string args = "run " + std::string(PECM_SOURCE_DIR) +
                           "/scenes/2d/sedov.toml --method pecm --quiet " + kSedov +
                           " --set output.every=0.025";
  const std::string half = " --set run.t_end=0.05";
  const fs::path full = freshDir("restart-full");
  ASSERT_EQ(runPecm(args + " --out " + full.string()).code, 0);
  const fs::path onTwo = freshDir("restart-half-on-2");
  ASSERT_EQ(runRanks(2, args + half + " --out " + onTwo.string()).code, 0);
  for (int ranks : {1, 3}) {
    const fs::path dir = freshDir("restart-continued-on-" + std::to_string(ranks));
    const std::string rest =
        " --out " + dir.string() + " --restart " + (onTwo / "sedov.h5").string();
    const CommandResult r = ranks == 1 ? runPecm(args + rest) : runRanks(ranks, args + rest);
    ASSERT_EQ(r.code, 0) << r.output;
    expectSameFile(full / "sedov.h5", dir / "sedov.h5");
  }
  const fs::path inPlace = freshDir("restart-half-on-1");
  ASSERT_EQ(runPecm(args + half + " --out " + inPlace.string()).code, 0);
  const CommandResult r = runRanks(
      2, args + " --out " + inPlace.string() + " --restart " + (inPlace / "sedov.h5").string());
  ASSERT_EQ(r.code, 0) << r.output;
  expectSameFile(full / "sedov.h5", inPlace / "sedov.h5");
  // A file that is not the scene's is the same bad input as on one rank, said once.
  const CommandResult bad = runRanks(
      2, "run " + std::string(PECM_SOURCE_DIR) +
             "/scenes/2d/sedov.toml --method pecm --quiet --set discretization.dx=0.025 "
             "--out " +
             freshDir("restart-other").string() + " --restart " + (full / "sedov.h5").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("are not the scene's"), std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find("error: "), bad.output.rfind("error: ")) << bad.output;
}

// The cells of a CSV line (no quoted commas in the columns read here).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(cells(line));
  return rows;
}

// pecm bench --ranks 1,2: each rung under mpirun on each count, a row per count with its ranks
// column (the last), the same numbers (the runs are bitwise) and the strong-scaling table.
TEST(Distributed, BenchRunsEachRungOnEachRankCount) {
  const fs::path dir = freshDir("bench");
  const std::string bench = "bench " + std::string(PECM_SOURCE_DIR) +
                            "/scenes/paper/ex4.toml --methods sph --set discretization.dx=1e-3 "
                            "--repeat 1 --out " +
                            dir.string();
  const CommandResult r = runPecm(bench + " --ranks 1,2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ranks 2 median"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("speed-up"), std::string::npos) << r.output;
  const auto rows = csvRows(dir / "ex4-bench.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].back(), "ranks");
  EXPECT_EQ(rows[1].back(), "1");
  EXPECT_EQ(rows[2].back(), "2");
  for (std::size_t c : {5u, 6u, 7u, 8u, 13u, 15u, 16u}) {  // status .. rhs_evals, L1_rho, dE_rel
    EXPECT_EQ(rows[1][c], rows[2][c]) << rows[0][c];
  }
  EXPECT_EQ(rows[2][5], "completed");
  std::ifstream md(dir / "ex4-bench.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Strong scaling"), std::string::npos) << text;
  const CommandResult bad = runPecm(bench + " --ranks 1,0");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--ranks: '0' is not a rank count"), std::string::npos) << bad.output;
}

// mpirun -n 2 pecm compare: every method on the ranks, rank 0's tables with a ranks column,
// the numbers and the files of the one-rank compare.
TEST(Distributed, CompareRunsEveryMethodOnTheRanks) {
  const std::string args = "compare " + std::string(PECM_SOURCE_DIR) +
                           "/scenes/paper/ex4.toml --methods sph,pecm --quiet --set "
                           "discretization.dx=1e-3 --out ";
  const fs::path serial = freshDir("compare-serial"), ranks = freshDir("compare-ranks");
  ASSERT_EQ(runPecm(args + serial.string()).code, 0);
  const CommandResult r = runRanks(2, args + ranks.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto one = csvRows(serial / "ex4-compare.csv"), two = csvRows(ranks / "ex4-compare.csv");
  ASSERT_EQ(one.size(), 3u);
  ASSERT_EQ(two.size(), 3u);
  const std::size_t wall =
      static_cast<std::size_t>(std::find(one[0].begin(), one[0].end(), "wall_s") - one[0].begin());
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(one[k].back(), "1");
    EXPECT_EQ(two[k].back(), "2");
    for (std::size_t c = 0; c < wall; ++c) EXPECT_EQ(one[k][c], two[k][c]) << one[0][c];
  }
  for (const char* m : {"sph", "pecm"}) {
    expectSameFile(serial / ("ex4-" + std::string(m) + ".h5"),
                   ranks / ("ex4-" + std::string(m) + ".h5"));
  }
  EXPECT_TRUE(fs::exists(ranks / "ex4-exact.csv"));
}

// cspm on the ideal reading of example 4 at 1 mm: the metal and the products interpenetrate
// (tests/test_reliability.cpp); the interface lies between the two ranks' parts.
TEST(Distributed, AnUnstableRunStopsEveryRankWithOneMessage) {
  const fs::path dir = freshDir("unstable");
  const CommandResult r = runRanks(2, "run " + std::string(PECM_SOURCE_DIR) +
                                          "/scenes/paper/ex4-ideal.toml --method cspm --quiet "
                                          "--set discretization.dx=1e-3 --out " +
                                          dir.string());
  EXPECT_EQ(r.code, 3) << r.output;
  // Rank 0 says it once, naming the rank whose check failed.
  EXPECT_NE(r.output.find("unstable: rank 0: particles passed each other at t = "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("unstable: "), r.output.rfind("unstable: ")) << r.output;
  const pecm::io::Hdf5Reader file(dir / "ex4-ideal.h5");
  EXPECT_EQ(file.attribute("status"), "aborted");
  ASSERT_GE(file.snapshots().size(), 2u);
  EXPECT_EQ(file.snapshots().back().status, "aborted");
  // The same stop as on one rank, at the same time.
  const fs::path serial = freshDir("unstable-serial");
  ASSERT_EQ(runPecm("run " + std::string(PECM_SOURCE_DIR) +
                    "/scenes/paper/ex4-ideal.toml --method cspm --quiet "
                    "--set discretization.dx=1e-3 --out " +
                    serial.string())
                .code,
            3);
  const pecm::io::Hdf5Reader one(serial / "ex4-ideal.h5");
  ASSERT_EQ(one.snapshots().size(), file.snapshots().size());
  expectSameFields(one.read(one.snapshots().size() - 1), file.read(file.snapshots().size() - 1),
                   "the aborted snapshot");
}

// SIGTERM to one rank: every rank stops after the same step (the signal is reduced over the
// ranks each step), the file's last snapshot is that step's, and the ranks exit with 143.
TEST(Distributed, ASignalToOneRankStopsEveryRank) {
  const fs::path dir = freshDir("signal");
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const std::string run = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm run " +
                          std::string(PECM_SOURCE_DIR) + "/scenes/2d/noh.toml --quiet --out " +
                          dir.string();
  const CommandResult r = runShell("(mpirun -n 2 --bind-to none -x OMP_NUM_THREADS=1 " + run +
                                   " & pid=$!; sleep 2; pgrep -f -- '" + run +
                                   "' | tail -1 | xargs kill -TERM; wait $pid)");
  EXPECT_EQ(r.code, 143) << r.output;
  EXPECT_NE(r.output.find("interrupted: stopped by signal 15"), std::string::npos) << r.output;
  const pecm::io::Hdf5Reader file(dir / "noh.h5");
  EXPECT_EQ(file.attribute("status"), "interrupted");
  const auto last = file.read(file.snapshots().size() - 1);
  EXPECT_EQ(last.x.size(), 2 * last.id.size());
}

// A restart through a program burn: the file written on 2 ranks holds the regrouped cloud (ids in
// the one-rank order); 3 ranks take each particle's place from it and go on as one rank does.
TEST(Distributed, ARestartContinuesThroughMassTransferOnOtherRanks) {
  const std::string args = "run " + std::string(PECM_SOURCE_DIR) +
                           "/scenes/multiphysics/detonation-tnt.toml --quiet --set "
                           "output.every=2e-6 --set run.t_end=6e-6";
  const fs::path full = freshDir("burn-restart-full"), half = freshDir("burn-restart-half"),
                 rest = freshDir("burn-restart-rest");
  ASSERT_EQ(runPecm(args + " --out " + full.string()).code, 0);
  ASSERT_EQ(runRanks(2, args + " --set run.t_end=4e-6 --out " + half.string()).code, 0);
  const CommandResult r = runRanks(
      3, args + " --out " + rest.string() + " --restart " + (half / "detonation-tnt.h5").string());
  ASSERT_EQ(r.code, 0) << r.output;
  expectSameFile(full / "detonation-tnt.h5", rest / "detonation-tnt.h5");
  const pecm::io::Hdf5Reader file(full / "detonation-tnt.h5");
  EXPECT_NE(file.read(1).id, file.read(3).id);  // the order did change on the way
}

}  // namespace
