// Reliability (docs/stability.md, docs/output-format.md): the per-step guards stop a run with
// exit code 3 and an aborted last snapshot; signals stop it with 130/143 and an interrupted one;
// a restart from a snapshot reproduces the uninterrupted run bitwise; the same run twice writes
// the same numbers.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/catalog/EosModule.hpp"
#include "framework/io/Hdf5Reader.hpp"
#include "framework/run/RunGuards.hpp"
#include "tests/PecmCommand.hpp"
#include "tests/SameFields.hpp"
#include "tests/SourceScene.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pecm;

using Result = test::CommandResult;
using test::expectSameFields;

Result pecmCommand(const std::string& args, const std::string& prefix = "") {
  return test::runPecm(args + " --quiet", prefix);
}

std::string scene(const std::string& file) {
  return std::string(PECM_SOURCE_DIR) + "/" + file;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "reliability" / name;
  fs::remove_all(dir);
  return dir;
}

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// cspm on the ideal reading of example 4 at 1 mm: the metal and the products interpenetrate by
// more than half a smoothing length (docs/stability.md).
TEST(Guards, ParticlesPassingEachOtherStopTheRunWithAnAbortedSnapshot) {
  const fs::path out = freshDir("order");
  const Result r = pecmCommand("run " + scene("scenes/paper/ex4-ideal.toml") +
                               " --method cspm --set discretization.dx=1e-3 --out " + out.string());
  ASSERT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("unstable: particles passed each other at t = "), std::string::npos)
      << r.output;
  for (const char* part :
       {", step ", "of matter 'metal'", "of matter 'products'", "smoothing lengths right of",
        "order_tolerance = 0.5", "likely cause", "pair_state = \"riemann-interface\""}) {
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  }
  io::Hdf5Reader file(out / "ex4-ideal.h5");
  EXPECT_EQ(file.attribute("status"), "aborted");
  EXPECT_NE(file.attribute("status_reason").find("particles passed each other"), std::string::npos);
  const auto& list = file.snapshots();
  ASSERT_GE(list.size(), 2u);
  for (std::size_t k = 0; k + 1 < list.size(); ++k) EXPECT_EQ(list[k].status, "complete") << k;
  const io::SnapshotData last = file.read(list.size() - 1);
  EXPECT_EQ(last.status, "aborted");
  EXPECT_NE(last.reason.find("particles passed each other"), std::string::npos);
  EXPECT_GT(last.time, list[list.size() - 2].time);
  EXPECT_LT(last.time, 5e-5);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const io::SnapshotData s = file.read(k);
    EXPECT_TRUE(allFinite(s.x) && allFinite(s.v) && allFinite(s.rho) && allFinite(s.e) &&
                allFinite(s.p) && allFinite(s.c))
        << "snapshot " << k;
  }
  EXPECT_EQ(file.history().size(), list.size());
}

// The order check on a hand-made 1D state: shallow passings are counted, a deep one stops the
// run; in a periodic domain a particle wrapped across the period's end is still in order.
TEST(Guards, OrderCheckCountsShallowPassingsAndIsCyclicWhenPeriodic) {
  test::SourceScene s("scenes/sod.toml", {"discretization.dx=0.1", "boundary.x=\"periodic\""});
  Simulation<1> sim(s.scene, s.catalog);
  ParticleCloud<1> cloud = sim.cloud();
  const std::size_t n = cloud.size();
  ASSERT_GE(n, 4u);
  std::vector<double> x0(cloud.x(), cloud.x() + n);
  const double h = cloud.h[0];
  const double length = 1.0;  // sod.toml: [0, 0.5] and [0.5, 1]
  {
    RunGuards<1> guards(s.scene.guards, sim.matters(), length);
    guards.start(x0.data(), n);
    // The last particle moves past the period's end and is wrapped to the front.
    cloud.x()[n - 1] = x0[n - 1] + 0.5 * (length - x0[n - 1] + x0[0]) - length;
    guards.afterStep(cloud, 0.1, 1, 1.0, 0.5, "");
    EXPECT_EQ(guards.inversionSteps(), 0);
    // Particle 1 passes particle 2 by 0.2 h: counted, not stopped.
    cloud.x()[1] = x0[2] + 0.2 * h;
    guards.afterStep(cloud, 0.2, 2, 1.0, 0.5, "");
    EXPECT_EQ(guards.inversionSteps(), 1);
    EXPECT_NEAR(guards.deepestInversion(), 0.2, 1e-9);
    // By 0.6 h: stopped.
    cloud.x()[1] = x0[2] + 0.6 * h;
    EXPECT_THROW(guards.afterStep(cloud, 0.3, 3, 1.0, 0.5, ""), UnstableError);
  }
  {
    RunGuards<1> guards(s.scene.guards, sim.matters(), 0.0);  // not periodic: the wrap is a pass
    guards.start(x0.data(), n);
    cloud.x()[1] = x0[1];
    EXPECT_THROW(guards.afterStep(cloud, 0.1, 1, 1.0, 0.5, ""), UnstableError);
  }
}

// A specific energy below the EOS's bound (an ideal gas's e < 0) is caught at the stage with the
// particle, matter and bound named, before the EOS turns it into a NaN sound speed.
TEST(Guards, EnergyBelowTheEosBoundIsNamed) {
  test::SourceScene s("scenes/sod.toml", {"discretization.dx=0.1"});
  Simulation<1> sim(s.scene, s.catalog);
  const auto& cloud = sim.cloud();
  std::vector<double> e(cloud.e(), cloud.e() + cloud.size());
  StageContext<1> stage = test::stateStage(sim, e.data());
  checkPhysicalState(stage, sim.matters());
  e[2] = -1.0;
  try {
    checkPhysicalState(stage, sim.matters());
    FAIL() << "expected a non-physical state";
  } catch (const NonPhysicalStateError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("particle 2 of matter 'left'"), std::string::npos) << what;
    EXPECT_NE(what.find("below the bound of its EOS (ideal-gas: e >= 0"), std::string::npos)
        << what;
  }
  // Within the round-off band below the bound (1e-12 of |e| + v^2/2: 5e-13 at v = 1) the state
  // passes.
  std::vector<double> v(cloud.v(), cloud.v() + cloud.size());
  v[2] = 1.0;
  stage.v = v.data();
  e[2] = -1e-20;
  EXPECT_NO_THROW(checkPhysicalState(stage, sim.matters()));
  e[2] = -1e-6;
  EXPECT_THROW(checkPhysicalState(stage, sim.matters()), NonPhysicalStateError);
}

// A cold gas (e = 0) against a wall, with a free far end: a planar Noh problem (rho 4 behind a
// shock at x = t / 3). The free-end particle stays at e = 0 with a round-off rate (-2.6e-70
// W/kg on crksph, -1.3e-317 on rkpm), which set the positivity step to 0 before the round-off
// band (docs/decisions.md): crksph stopped at t = 0.620, rkpm at 0.552. Both now run to t_end,
// with the shocked gas at Noh's density (measured 3.96 and 3.80 over x in (0.05, 0.2)).
TEST(Guards, ColdGasWithRoundOffRatesRunsToTheEnd) {
  const std::string scene = R"(
[run]
t_end = 0.8
method = "sph"
dimension = 1
[discretization]
dx = 0.01
[output]
every = 0.4
[boundary]
x = ["wall", "free"]
[[matter]]
name = "gas"
class = "fluid"
region = { x = [0.0, 1.0] }
rho = 1.0
e = 0.0
v = -1.0
eos = { type = "ideal-gas", gamma = 1.6666666666666667 }
)";
  for (const std::string method : {"crksph", "rkpm"}) {
    test::TextScene s(scene, {"run.method=\"" + method + "\""});
    Simulation<1> sim(s.scene, s.catalog);
    const RunSummary r = test::runWithoutOutput(sim);
    EXPECT_NEAR(r.endTime, 0.8, 1e-12) << method;
    const auto& cloud = sim.cloud();
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double x = cloud.x()[i];
      if (x > 0.05 && x < 0.2) {
        sum += cloud.rho()[i];
        ++count;
      }
    }
    ASSERT_GT(count, 5) << method;
    EXPECT_NEAR(sum / count, 4.0, 0.2) << method;
  }
}

// SIGTERM and SIGINT finish the step, write a last snapshot marked interrupted and exit 143/130.
TEST(Signals, TermAndIntStopWithAFinalSnapshot) {
  for (const auto& [signal, code] : {std::pair<std::string, int>{"TERM", 143}, {"INT", 130}}) {
    const fs::path out = freshDir("signal-" + signal);
    const Result r = pecmCommand("run " + scene("scenes/paper/ex4.toml") +
                                     " --set discretization.dx=1e-4 --out " + out.string(),
                                 "timeout --preserve-status -s " + signal + " 2 ");
    ASSERT_EQ(r.code, code) << r.output;
    EXPECT_NE(r.output.find("interrupted: stopped by signal"), std::string::npos) << r.output;
    io::Hdf5Reader file(out / "ex4.h5");
    EXPECT_EQ(file.attribute("status"), "interrupted");
    const auto& list = file.snapshots();
    ASSERT_GE(list.size(), 2u);
    EXPECT_EQ(list.back().status, "interrupted");
    EXPECT_GT(list.back().step, 0);
    const io::SnapshotData last = file.read(list.size() - 1);
    EXPECT_TRUE(allFinite(last.x) && allFinite(last.rho) && allFinite(last.e));
  }
}

// A run to T and a run to T/2 restarted to T give the same fields bit for bit, in place (the
// restart file is the output) and into another folder (a copy). Walls: buffer boundaries size
// their buffers by t_end, so a longer t_end is another set of particles.
class Restart : public ::testing::TestWithParam<std::string> {};

TEST_P(Restart, ContinuesBitwise) {
  const std::string method = GetParam();  // "NAME" or "NAME+leapfrog"
  const std::size_t plus = method.find('+');
  const std::string integrator =
      plus == std::string::npos
          ? ""
          : " --set integrator.type=\\\"leapfrog\\\" --set integrator.cfl=0.5";
  const std::string common = " --method " + method.substr(0, plus) + integrator +
                             " --set output.every=0.02 --set boundary.x=\\\"wall\\\" --set "
                             "discretization.dx=5e-3";
  const fs::path full = freshDir(method + "-full"), half = freshDir(method + "-half"),
                 moved = freshDir(method + "-moved");
  const std::string sod = scene("scenes/sod.toml");
  ASSERT_EQ(pecmCommand("run " + sod + common + " --out " + full.string()).code, 0);
  ASSERT_EQ(pecmCommand("run " + sod + common + " --set run.t_end=0.1 --out " + half.string()).code,
            0);
  const fs::path halfFile = half / "sod.h5";
  const Result r = pecmCommand("run " + sod + common + " --out " + moved.string() + " --restart " +
                               halfFile.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(pecmCommand("run " + sod + common + " --out " + half.string() + " --restart " +
                        halfFile.string())
                .code,
            0);
  io::Hdf5Reader a(full / "sod.h5");
  for (const fs::path& other : {halfFile, moved / "sod.h5"}) {
    io::Hdf5Reader b(other);
    EXPECT_EQ(b.attribute("status"), "complete");
    ASSERT_EQ(a.snapshots().size(), b.snapshots().size()) << other;
    for (std::size_t k = 0; k < a.snapshots().size(); ++k) {
      expectSameFields(a.read(k), b.read(k), other.string() + " snapshot " + std::to_string(k));
    }
    const auto ha = a.history(), hb = b.history();
    ASSERT_EQ(ha.size(), hb.size());
    for (std::size_t k = 0; k < ha.size(); ++k) EXPECT_EQ(ha[k].total, hb[k].total) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, Restart,
                         ::testing::Values("sph", "pecm", "crksph", "sph-gradh", "gsph",
                                           "sph+leapfrog", "sph-gradh+leapfrog"));

// A burn regroups the cloud whenever particles change matter: the restart takes the snapshot's
// particle order and matters, and goes on bit for bit.
TEST(Restart, ContinuesBitwiseThroughMassTransfer) {
  const std::string burn = scene("scenes/multiphysics/detonation-tnt.toml");
  const std::string common = " --set output.every=2e-6 --set run.t_end=6e-6";
  const fs::path full = freshDir("burn-full"), half = freshDir("burn-half"),
                 moved = freshDir("burn-moved");
  ASSERT_EQ(pecmCommand("run " + burn + common + " --out " + full.string()).code, 0);
  ASSERT_EQ(
      pecmCommand("run " + burn + common + " --set run.t_end=4e-6 --out " + half.string()).code, 0);
  const fs::path halfFile = half / "detonation-tnt.h5";
  const Result r = pecmCommand("run " + burn + common + " --out " + moved.string() + " --restart " +
                               halfFile.string());
  ASSERT_EQ(r.code, 0) << r.output;
  io::Hdf5Reader a(full / "detonation-tnt.h5"), b(moved / "detonation-tnt.h5");
  ASSERT_EQ(a.snapshots().size(), 4u);
  ASSERT_EQ(b.snapshots().size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    expectSameFields(a.read(k), b.read(k), "snapshot " + std::to_string(k));
  }
  EXPECT_NE(a.read(1).id, a.read(3).id);  // the order did change on the way
  const auto ha = a.history(), hb = b.history();
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t k = 0; k < ha.size(); ++k) {
    EXPECT_EQ(ha[k].total, hb[k].total) << k;
    EXPECT_EQ(ha[k].external, hb[k].external) << k;
  }
}

TEST(Restart, BadRestartFilesAreInputErrors) {
  const fs::path out = freshDir("restart-bad");
  const std::string sod = scene("scenes/sod.toml");
  Result r = pecmCommand("run " + sod + " --out " + out.string() + " --restart /nonexistent.h5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--restart /nonexistent.h5: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(pecmCommand("run " + sod + " --set run.t_end=0.05 --out " + out.string()).code, 0);
  r = pecmCommand("run " + sod + " --set discretization.dx=2e-2 --out " + out.string() +
                  "-other --restart " + (out / "sod.h5").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("are not the scene's"), std::string::npos) << r.output;
  r = pecmCommand("run " + sod + " --set run.t_end=0.05 --out " + out.string() + "-other " +
                  "--restart " + (out / "sod.h5").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("raise run.t_end"), std::string::npos) << r.output;
}

// A damaged restart file is bad input (exit 2) that names the snapshot and the dataset: a
// missing dataset (it ended with exit 1 and HDF5's own words), a NaN, duplicate ids.
TEST(Restart, DamagedRestartFilesAreInputErrors) {
  const fs::path out = freshDir("restart-damaged");
  const std::string sod = scene("scenes/sod.toml");
  ASSERT_EQ(pecmCommand("run " + sod + " --set run.t_end=0.05 --out " + out.string()).code, 0);
  const std::string last = io::Hdf5Reader(out / "sod.h5").snapshots().back().name;
  // Each damage on a copy of the file, through the HDF5 library.
  auto damaged = [&](const std::string& name, auto&& damage) {
    const fs::path file = out / (name + ".h5");
    fs::copy_file(out / "sod.h5", file, fs::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    damage(f, "snapshots/" + last + "/");
    H5Fclose(f);
    return pecmCommand("run " + sod + " --out " + (out / name).string() + " --restart " +
                       file.string());
  };
  // Reads dataset `path` of type `type`, changes it with `change`, writes it back.
  auto rewrite = [](hid_t f, const std::string& path, hid_t type, auto&& change) {
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<typename std::decay_t<decltype(change)>::value_type> values(
        static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    change.apply(values);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(d);
  };
  struct NanAt3 {
    using value_type = double;
    void apply(std::vector<double>& v) const { v[3] = std::nan(""); }
  };
  struct FirstIdTwice {
    using value_type = std::int64_t;
    void apply(std::vector<std::int64_t>& v) const { v[1] = v[0]; }
  };
  const std::string prefix = "snapshot " + last + ": ";
  Result r = damaged(
      "no-e", [](hid_t f, const std::string& g) { H5Ldelete(f, (g + "e").c_str(), H5P_DEFAULT); });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(prefix), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'e'"), std::string::npos) << r.output;
  r = damaged("nan-rho", [&](hid_t f, const std::string& g) {
    rewrite(f, g + "rho", H5T_NATIVE_DOUBLE, NanAt3{});
  });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(prefix + "dataset 'rho' holds nan at particle 3"), std::string::npos)
      << r.output;
  r = damaged("twice", [&](hid_t f, const std::string& g) {
    rewrite(f, g + "id", H5T_NATIVE_INT64, FirstIdTwice{});
  });
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(prefix + "dataset 'id' holds 0 twice"), std::string::npos) << r.output;
  // A file cut short (a copy that stopped half way): not a pecm output file any more.
  const fs::path cut = out / "cut.h5";
  fs::copy_file(out / "sod.h5", cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  r = pecmCommand("run --restart " + cut.string() + " --out " + (out / "cut").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--restart " + cut.string() + ": "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "cut"));
}

// The same scene run twice writes the same numbers in every snapshot and the history.
TEST(Determinism, SameSceneTwiceIsBitwiseIdentical) {
  const fs::path one = freshDir("det-1"), two = freshDir("det-2");
  const std::string args =
      "run " + scene("scenes/paper/ex4.toml") + " --set discretization.dx=2e-3 --out ";
  ASSERT_EQ(pecmCommand(args + one.string()).code, 0);
  ASSERT_EQ(pecmCommand(args + two.string()).code, 0);
  io::Hdf5Reader a(one / "ex4.h5"), b(two / "ex4.h5");
  ASSERT_EQ(a.snapshots().size(), b.snapshots().size());
  for (std::size_t k = 0; k < a.snapshots().size(); ++k) {
    expectSameFields(a.read(k), b.read(k), "snapshot " + std::to_string(k));
  }
  const auto ha = a.history(), hb = b.history();
  for (std::size_t k = 0; k < ha.size(); ++k) EXPECT_EQ(ha[k].total, hb[k].total) << k;
}

}  // namespace

namespace {

// Lattice jitter (the stress map's layouts): each coordinate moves by at most `jitter` spacings,
// uniformly, the same on every run, another layout for another seed.
TEST(Layout, JitterMovesParticlesWithinTheirCellsReproducibly) {
  auto positions = [](const std::string& jitter, const std::string& seed) {
    test::SourceScene s("scenes/sod.toml",
                        {"discretization.dx=0.005", "boundary.x=\"wall\"",
                         "discretization.jitter=" + jitter, "discretization.jitter_seed=" + seed});
    Simulation<1> sim(s.scene, s.catalog);
    return std::vector<double>(sim.cloud().x(), sim.cloud().x() + sim.cloud().size());
  };
  const auto lattice = positions("0", "1"), a = positions("0.2", "1"), b = positions("0.2", "1"),
             c = positions("0.2", "2");
  ASSERT_EQ(lattice.size(), a.size());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double largest = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double moved = std::abs(a[i] - lattice[i]) / 0.005;
    largest = std::max(largest, moved);
    mean += moved / static_cast<double>(a.size());
  }
  EXPECT_LE(largest, 0.2 + 1e-12);
  EXPECT_GT(largest, 0.19);
  EXPECT_NEAR(mean, 0.1, 0.01);  // uniform in [-0.2, 0.2]: mean |offset| 0.1 (200 particles)
}

// pecm stress classifies: sph runs the ideal reading of example 4 at 1 mm, cspm is stopped by
// the order guard, and a run that outlives --timeout is a hang (failed, exit 1).
TEST(Stress, ClassifiesStableStoppedAndFailedRuns) {
  const fs::path out = freshDir("stress");
  const std::string args = "stress --methods sph,cspm --scenes " +
                           scene("scenes/paper/ex4-ideal.toml") +
                           " --axis discretization.dx=1e-3 --axis integrator.cfl=0.5";
  Result r = pecmCommand(args + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream md(out / "stress.md");
  const std::string table((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(table.find("Runs: 2; stable 1, stopped 1, failed 0."), std::string::npos) << table;
  EXPECT_NE(table.find("| sph | ex4-ideal | s |"), std::string::npos) << table;
  EXPECT_NE(table.find("| cspm | ex4-ideal | T |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1 | cspm: particles passed each other at t |"), std::string::npos)
      << table;
  // The runs were children of a private copy of the program and its libraries (safe from a
  // rebuild of the build tree during the map): byte-identical to the build's, and it runs.
  const fs::path build = PECM_TEST_BINARY_DIR;
  auto bytes = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  for (const char* lib :
       {"libpecm_kernels.so", "libpecm_io.so", "libpecm_scene.so", "libpecm_core.so",
        "libpecm_exact.so", "libpecm_neighbors.so", "libpecm_diagnostics.so", "libpecm_time.so",
        "libpecm_module.so", "libpecm_catalog.so", "libpecm_run.so", "libpecm_materials.so",
        "libpecm_physics.so"}) {
    ASSERT_TRUE(fs::exists(out / "program" / "lib" / lib)) << lib;
    EXPECT_EQ(bytes(out / "program" / "lib" / lib), bytes(build / "lib" / lib)) << lib;
  }
  EXPECT_EQ(bytes(out / "program" / "pecm"), bytes(build / "bin" / "pecm"));
  const Result copy = test::runShell("LD_LIBRARY_PATH=" + (out / "program" / "lib").string() + " " +
                                     (out / "program" / "pecm").string() + " check " +
                                     scene("scenes/paper/ex4-ideal.toml"));
  EXPECT_EQ(copy.code, 0) << copy.output;
  r = pecmCommand(args + " --timeout 0.001 --out " + out.string() + "-hang");
  EXPECT_EQ(r.code, 1) << r.output;
  std::ifstream csv(out.string() + "-hang/stress.csv");
  const std::string rows((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(rows.find(",failed,-1,"), std::string::npos) << rows;
  EXPECT_NE(rows.find("timed out (a hang)"), std::string::npos) << rows;
}

}  // namespace
