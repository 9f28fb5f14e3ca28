// How a result was made travels with it (docs/output-format.md, "Provenance"): the HDF5 root
// records the effective scene, which reproduces the run bit for bit without the command line;
// a restart needs no repeated --set, and continues a finished run to a later t_end. And the
// checks a scene passes before it runs (framework/run/Plausibility.hpp): each warning names
// its key, and --strict makes it an error (exit 2) before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "framework/base/Sha256.hpp"
#include "framework/io/Hdf5Reader.hpp"

#include <hdf5.h>
#include "tests/PecmCommand.hpp"
#include "tests/SameFields.hpp"

namespace fs = std::filesystem;
using pecm::test::expectSameFields;
using pecm::test::runPecm;

namespace {

const std::string kSod = std::string(PECM_SOURCE_DIR) + "/scenes/sod.toml";

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PECM_TEST_BINARY_DIR) / "provenance" / name;
  fs::remove_all(dir);
  return dir;
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectSameRun(const fs::path& a, const fs::path& b) {
  const pecm::io::Hdf5Reader ra(a), rb(b);
  ASSERT_EQ(ra.snapshots().size(), rb.snapshots().size()) << a << " " << b;
  for (std::size_t k = 0; k < ra.snapshots().size(); ++k) {
    expectSameFields(ra.read(k), rb.read(k), b.string() + " snapshot " + std::to_string(k));
  }
}

}  // namespace

TEST(Provenance, TheRecordedSceneReproducesTheRunBitwise) {
  const fs::path first = freshDir("overrides"), again = freshDir("recorded");
  const std::string set =
      " --method crksph --set discretization.dx=5e-3 --set run.t_end=0.05 --set "
      "integrator.cfl=0.4";
  auto r = runPecm("run " + kSod + set + " --quiet --out " + first.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const pecm::io::Hdf5Reader file(first / "sod.h5");
  EXPECT_EQ(file.attribute("scene"), fileText(kSod));
  EXPECT_EQ(file.attribute("scene_file"), kSod);
  EXPECT_EQ(file.attribute("scene_sha256"), pecm::sha256Hex(fileText(kSod)));
  EXPECT_EQ(file.attribute("overrides"),
            "run.method=\"crksph\"\ndiscretization.dx=5e-3\nrun.t_end=0.05\nintegrator.cfl=0.4\n");
  EXPECT_EQ(file.attribute("method"), "crksph");
  EXPECT_FALSE(file.attribute("build_flags").empty());
  const std::string effective = file.attribute("scene_effective");
  EXPECT_NE(effective.find("t_end = 0.050000000000000003"), std::string::npos) << effective;
  // The effective scene alone, no command line: the same run, bit for bit.
  fs::create_directories(again);
  std::ofstream(again / "sod.toml") << effective;
  r = runPecm("run " + (again / "sod.toml").string() + " --quiet --out " + again.string());
  ASSERT_EQ(r.code, 0) << r.output;
  expectSameRun(first / "sod.h5", again / "sod.h5");
}

TEST(Provenance, RecordsEachPluginWithItsChecksum) {
  const fs::path out = freshDir("plugin");
  const auto r =
      runPecm("run " + std::string(PECM_SOURCE_DIR) + "/scenes/multiphysics/beam-slab.toml" +
              " --quiet --set plugins=[\\\"libpecm_body_force.so\\\"] --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string plugins = pecm::io::Hdf5Reader(out / "beam-slab.h5").attribute("plugins");
  const fs::path library = fs::path(PECM_TEST_BINARY_DIR) / "lib" / "libpecm_body_force.so";
  EXPECT_EQ(plugins, library.string() + " sha256:" + pecm::sha256Hex(fileText(library)));
}

// The restart takes the scene the file records: no --set repeated, and a later t_end.
TEST(Provenance, RestartWithoutTheSceneContinuesBitwise) {
  const fs::path full = freshDir("full"), half = freshDir("half"), moved = freshDir("moved");
  const std::string common =
      " --quiet --method sph --set output.every=0.02 --set boundary.x=\\\"wall\\\" --set "
      "discretization.dx=5e-3";
  ASSERT_EQ(runPecm("run " + kSod + common + " --out " + full.string()).code, 0);
  ASSERT_EQ(runPecm("run " + kSod + common + " --set run.t_end=0.1 --out " + half.string()).code,
            0);
  const auto r = runPecm("run --restart " + (half / "sod.h5").string() +
                         " --set run.t_end=0.2 --quiet --out " + moved.string());
  ASSERT_EQ(r.code, 0) << r.output;
  expectSameRun(full / "sod.h5", moved / "sod.h5");
  const pecm::io::Hdf5Reader continued(moved / "sod.h5");
  EXPECT_NE(continued.attribute("overrides").find("run.t_end=0.2"), std::string::npos);
  // The scene file the results come from stays the first run's.
  EXPECT_EQ(continued.attribute("scene_file"), kSod);
  EXPECT_EQ(continued.attribute("scene"), fileText(kSod));
}

// Buffers are sized by boundary.buffer_time (t_end unless set): a first run sized for the later
// time extends bit for bit into the uninterrupted run; one that was not keeps its particles,
// runs to the new time and warns that its buffers were sized for the earlier one.
TEST(Provenance, RestartExtendsABufferedRunToALaterTime) {
  const fs::path full = freshDir("buffered-full"), sized = freshDir("buffered-sized"),
                 thin = freshDir("buffered-thin");
  const std::string common =
      " --quiet --method sph --set output.every=0.025 --set discretization.dx=5e-3";
  ASSERT_EQ(runPecm("run " + kSod + common + " --out " + full.string()).code, 0);
  ASSERT_EQ(runPecm("run " + kSod + common +
                    " --set run.t_end=0.1 --set boundary.buffer_time=0.2 --out " + sized.string())
                .code,
            0);
  auto r = runPecm("run --restart " + (sized / "sod.h5").string() + " --set run.t_end=0.2" +
                   " --quiet --out " + sized.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  expectSameRun(full / "sod.h5", sized / "sod.h5");

  ASSERT_EQ(runPecm("run " + kSod + common + " --set run.t_end=0.1 --out " + thin.string()).code,
            0);
  const std::size_t particles = pecm::io::Hdf5Reader(thin / "sod.h5").read(0).rho.size();
  r = runPecm("run --restart " + (thin / "sod.h5").string() + " --set run.t_end=0.2 --out " +
              thin.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("boundary.buffer_time: the buffers are sized for t = 0.1 s"),
            std::string::npos)
      << r.output;
  const pecm::io::Hdf5Reader extended(thin / "sod.h5");
  EXPECT_EQ(extended.attribute("status"), "complete");
  const auto last = extended.read(extended.snapshots().size() - 1);
  EXPECT_DOUBLE_EQ(last.time, 0.2);
  EXPECT_EQ(last.rho.size(), particles);
  EXPECT_LT(particles, pecm::io::Hdf5Reader(full / "sod.h5").read(0).rho.size());
}

TEST(Provenance, ARestartFileWithoutARecordedSceneNeedsTheScene) {
  const fs::path out = freshDir("no-scene");
  fs::create_directories(out);
  std::ofstream(out / "empty.h5") << "not hdf5";
  const auto r = runPecm("run --restart " + (out / "empty.h5").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--restart " + (out / "empty.h5").string() + ": "), std::string::npos)
      << r.output;
}

// Two scenes with the same stem into one folder: the second is refused (exit 2) unless --force.
TEST(Output, AnotherScenesResultsAreNotOverwritten) {
  const fs::path out = freshDir("collide");
  const std::string source = std::string(PECM_SOURCE_DIR) + "/scenes/";
  const std::string coarse = " --quiet --set run.t_end=0.05 --out " + out.string();
  ASSERT_EQ(runPecm("run " + source + "2d/noh.toml --set discretization.dx=0.05" + coarse).code, 0);
  auto r = runPecm("run " + source + "3d/noh.toml --set discretization.dx=0.1" + coarse);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("holds the results of " + source + "2d/noh.toml"), std::string::npos)
      << r.output;
  EXPECT_EQ(pecm::io::Hdf5Reader(out / "noh.h5").dimension(), 2);
  // The same scene again replaces its own results; --force replaces the other's.
  EXPECT_EQ(runPecm("run " + source + "2d/noh.toml --set discretization.dx=0.05" + coarse).code, 0);
  r = runPecm("run " + source + "3d/noh.toml --set discretization.dx=0.1 --force" + coarse);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(pecm::io::Hdf5Reader(out / "noh.h5").dimension(), 3);
}

// Snapshots flag the particles a buffer made (region 1): exactly those beyond their matter's
// region, [-1, 0] and [0, 1] in ex4.
TEST(Output, RegionFlagsTheBuffersParticles) {
  const fs::path out = freshDir("region");
  const auto r = runPecm("run " + std::string(PECM_SOURCE_DIR) + "/scenes/paper/ex4.toml" +
                         " --method sph --quiet --set discretization.dx=2e-3 --set run.t_end=1e-6" +
                         " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = pecm::io::Hdf5Reader(out / "ex4.h5").read(0);
  ASSERT_EQ(s.region.size(), s.rho.size());
  std::size_t buffer = 0;
  for (std::size_t i = 0; i < s.region.size(); ++i) {
    const bool outside = s.x[i] < -1.0 || s.x[i] > 1.0;
    EXPECT_EQ(s.region[i], outside ? 1 : 0) << "particle " << i << " at x = " << s.x[i];
    buffer += s.region[i];
  }
  EXPECT_GT(buffer, 10u);
  const std::string xdmf = fileText(out / "ex4.xdmf");
  EXPECT_NE(xdmf.find("<Information Name=\"matter\" Value=\"0 = metal, 1 = products\"/>"),
            std::string::npos);
  EXPECT_NE(xdmf.find("ex4.h5:/snapshots/000000/region"), std::string::npos);
}

// [output] checkpoint_every and fields: every fifth snapshot (and the last) holds every dataset,
// the others x, id, matter, m, rho and p; the XDMF lists what each holds; a restart continues from
// the last checkpoint (the snapshots after it are written again, bit for bit).
TEST(Output, CheckpointsAndAFieldSelection) {
  const fs::path out = freshDir("checkpoints"), full = freshDir("checkpoints-full");
  const std::string set =
      " --quiet --method sph --set discretization.dx=5e-3 --set boundary.x=\\\"wall\\\" --set "
      "output.every=0.02";
  const std::string select = " --set output.checkpoint_every=0.1 --set output.fields=[\\\"p\\\"]";
  ASSERT_EQ(runPecm("run " + kSod + set + select + " --out " + out.string()).code, 0);
  ASSERT_EQ(runPecm("run " + kSod + set + " --out " + full.string()).code, 0);
  const fs::path file = out / "sod.h5";
  {
    const pecm::io::Hdf5Reader r(file), all(full / "sod.h5");
    ASSERT_EQ(r.snapshots().size(), 11u);
    for (std::size_t k = 0; k < 11; ++k) {
      EXPECT_EQ(r.snapshots()[k].checkpoint, k % 5 == 0) << k;
      const auto s = r.read(k), a = all.read(k);
      EXPECT_EQ(s.rho, a.rho) << k;
      EXPECT_EQ(s.x, a.x) << k;
      if (k % 5 == 0) {
        expectSameFields(s, a, "checkpoint " + std::to_string(k));
      } else {
        EXPECT_TRUE(s.e.empty() && s.v.empty() && s.h.empty()) << k;
        EXPECT_EQ(s.p, a.p) << k;
      }
    }
  }
  const std::string xdmf = fileText(out / "sod.xdmf");
  EXPECT_NE(xdmf.find("sod.h5:/snapshots/000001/p<"), std::string::npos);
  EXPECT_EQ(xdmf.find("sod.h5:/snapshots/000001/e<"), std::string::npos);
  EXPECT_NE(xdmf.find("sod.h5:/snapshots/000005/e<"), std::string::npos);
  // The last checkpoint removed: the restart goes back to snapshot 5, not to snapshot 9.
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Ldelete(f, "snapshots/000010", H5P_DEFAULT);
  H5Fclose(f);
  const auto r = runPecm("run --restart " + file.string() + " --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const pecm::io::Hdf5Reader again(file), all(full / "sod.h5");
  ASSERT_EQ(again.snapshots().size(), 11u);
  expectSameFields(again.read(10), all.read(10), "the last checkpoint, written again");
  EXPECT_EQ(again.read(7).rho, all.read(7).rho);
}

TEST(Output, ACheckpointCadenceMustBeAMultiple) {
  auto r = runPecm("check " + kSod + " --set output.every=0.02 --set output.checkpoint_every=0.05" +
                   " --set output.fields=[\\\"p\\\"]");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("output.checkpoint_every: must be a whole multiple of output.every"),
            std::string::npos)
      << r.output;
  r = runPecm("check " + kSod + " --set output.fields=[\\\"pp\\\"]");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown field \"pp\"; did you mean \"p\"?"), std::string::npos)
      << r.output;
}
