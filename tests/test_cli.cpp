// The command line's own surface (ARCHITECTURE.md section 3): `pecm --version` is the version
// every output records, `pecm help [COMMAND]` gives one command's options, and an option that
// does not apply to the command is refused with exit 2 instead of being ignored.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "framework/io/Hdf5Reader.hpp"
#include "tests/PecmCommand.hpp"

using pecm::test::runPecm;

namespace {

const std::string kSod = std::string(PECM_SOURCE_DIR) + "/scenes/sod.toml";

}  // namespace

TEST(Cli, VersionIsTheOneTheOutputRecords) {
  const auto v = runPecm("--version");
  ASSERT_EQ(v.code, 0) << v.output;
  ASSERT_EQ(v.output.rfind("pecm ", 0), 0u) << v.output;
  const std::string version = v.output.substr(5, v.output.find('\n') - 5);
  // The project version and the commit it was built from.
  EXPECT_EQ(version.rfind("0.1.0", 0), 0u) << version;
  EXPECT_NE(v.output.find("build: "), std::string::npos) << v.output;
  const auto out = std::filesystem::temp_directory_path() / "pecm_cli_version";
  std::filesystem::remove_all(out);
  const auto r = runPecm("run " + kSod + " --quiet --set run.t_end=0.01 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(pecm::io::Hdf5Reader(out / "sod.h5").attribute("pecm_version"), version);
}

TEST(Cli, HelpOfOneCommandListsItsOptionsOnly) {
  const auto run = runPecm("help run");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("usage: pecm run SCENE.toml"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--restart"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("--ladder"), std::string::npos) << run.output;
  // `pecm run --help` is the same text.
  EXPECT_EQ(runPecm("run --help").output, run.output);
  const auto bench = runPecm("help bench");
  EXPECT_NE(bench.output.find("--ladder"), std::string::npos) << bench.output;
  EXPECT_EQ(bench.output.find("--restart"), std::string::npos) << bench.output;
  const auto bad = runPecm("help nosuch");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("unknown command 'nosuch'"), std::string::npos) << bad.output;
}

TEST(Cli, AnOptionOfAnotherCommandIsRefused) {
  // `pecm run --methods sph,pecm` ran one method with exit 0.
  const auto r = runPecm("run " + kSod + " --methods sph,pecm --out /nonexistent");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--methods does not apply to run (it is an option of compare, bench, "
                          "stress)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pecm help run"), std::string::npos) << r.output;
  const auto c = runPecm("compare " + kSod + " --method sph --out /nonexistent");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("--method does not apply to compare"), std::string::npos) << c.output;
  const auto u = runPecm("frobnicate");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.output.find("unknown command 'frobnicate'"), std::string::npos) << u.output;
}

// Where a scene is wrong: an override's error names the --set (not the one-line text it was
// parsed from), a misspelt required key is named before the key it hides, and names are
// suggested whatever their case.
TEST(Cli, SceneErrorsNameTheOverrideAndTheMisspeltKey) {
  const auto method = runPecm("check " + kSod + " --method SPH");
  EXPECT_EQ(method.code, 2);
  EXPECT_NE(method.output.find("sod.toml (--set run.method=\"SPH\"): run.method: unknown method "
                               "'SPH'; did you mean 'sph'?"),
            std::string::npos)
      << method.output;
  const auto key = runPecm("check " + kSod + " --set 'discretization.kernl=\"cubic_spline\"'");
  EXPECT_EQ(key.code, 2);
  EXPECT_NE(key.output.find("(--set discretization.kernl=\"cubic_spline\"): unknown key "
                            "'discretization.kernl'"),
            std::string::npos)
      << key.output;
  const auto file = std::filesystem::temp_directory_path() / "pecm_cli_t_ned.toml";
  {
    std::ifstream in(kSod);
    std::ofstream out(file);
    std::string line;
    while (std::getline(in, line)) {
      out << (line.rfind("t_end", 0) == 0 ? "t_ned" + line.substr(5) : line) << "\n";
    }
  }
  const auto missing = runPecm("check " + file.string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("unknown key 'run.t_ned' in [run]; did you mean 't_end'? (the "
                                "required key 'run.t_end' is missing)"),
            std::string::npos)
      << missing.output;
}

// Every script of apps/ answers --help with its usage (six of them crashed on it), and the
// helpers they import are the only exceptions.
TEST(Cli, EveryScriptAnswersHelp) {
  int scripts = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PECM_SOURCE_DIR) + "/apps")) {
    const auto name = entry.path().filename().string();
    if (entry.path().extension() != ".py" || name == "doc_blocks.py" || name == "script_usage.py") {
      continue;
    }
    ++scripts;
    const auto r = pecm::test::runShell("/usr/bin/python3 " + entry.path().string() + " --help");
    EXPECT_EQ(r.code, 0) << name << ": " << r.output;
    EXPECT_NE(r.output.find("usage"), std::string::npos) << name << ": " << r.output;
  }
  EXPECT_GE(scripts, 11);
}
