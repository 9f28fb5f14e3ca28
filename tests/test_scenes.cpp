// Bad scenes: `pecm check` and `pecm run` must exit with 2, name the file, the key (with its
// line) and what would be valid, and write nothing. One small scene per case in
// tests/data/bad_scenes/.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/PecmCommand.hpp"

namespace {

const std::string kRun = "[run]\nt_end = 1.0e-3\nmethod = \"sph\"\n";
const std::string kDisc = "[discretization]\ndx = 0.01\n";
std::string matter(const std::string& name, const std::string& x, const std::string& extra = "",
                   const std::string& eos = "{ type = \"ideal-gas\", gamma = 1.4 }") {
  return "[[matter]]\nname = \"" + name + "\"\nclass = \"fluid\"\nregion = { x = " + x +
         " }\nrho = 1.0\n" + (extra.empty() ? "p = 1.0\n" : extra) + "eos = " + eos + "\n";
}
const std::string kGood = kRun + kDisc + matter("a", "[0.0, 0.5]") + matter("b", "[0.5, 1.0]");

using Result = pecm::test::CommandResult;
using pecm::test::runPecm;

// The corpus tests/data/bad_scenes/NAME.toml: each file ends with its case, comment lines
// `# expect: TEXT` (substrings of the message) and `# args: ARGS` (extra command-line words).
struct Case {
  std::string name;
  std::filesystem::path file;
  std::vector<std::string> expected;
  std::string args;
};

std::vector<Case> corpus() {
  std::vector<Case> cases;
  const std::filesystem::path dir =
      std::filesystem::path(PECM_SOURCE_DIR) / "tests/data/bad_scenes";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    Case c{entry.path().stem().string(), entry.path(), {}, ""};
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# expect: ", 0) == 0) c.expected.push_back(line.substr(10));
      if (line.rfind("# args: ", 0) == 0) c.args = line.substr(8);
    }
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file.string();
}

class BadScene : public testing::TestWithParam<Case> {};

// pecm check and pecm run exit with 2, name the file and the problem, and run writes nothing.
TEST_P(BadScene, ExitsWithTwoNamesTheProblemAndWritesNothing) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.expected.empty()) << c.file << " has no '# expect:' line";
  const Result check = runPecm("check " + c.file.string() + " " + c.args);
  EXPECT_EQ(check.code, 2) << check.output;
  // A command-line error (an expectation starting with "--") names the option, not the file.
  if (c.expected.front().rfind("--", 0) != 0) {
    EXPECT_NE(check.output.find(c.file.string()), std::string::npos)
        << "file not named: " << check.output;
  }
  for (const auto& e : c.expected) {
    EXPECT_NE(check.output.find(e), std::string::npos)
        << "missing '" << e << "' in: " << check.output;
  }
  const auto out = std::filesystem::temp_directory_path() / "pecm_bad_scene_runs" / c.name;
  std::filesystem::remove_all(out);
  const Result run = runPecm("run " + c.file.string() + " " + c.args + " --out " + out.string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output, check.output);
  EXPECT_FALSE(std::filesystem::exists(out)) << "pecm run wrote " << out;
}

TEST(BadScene, TheCorpusHoldsAtLeastFortyCases) {
  EXPECT_GE(corpus().size(), 40u);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, testing::ValuesIn(corpus()),
                         [](const testing::TestParamInfo<Case>& p) { return p.param.name; });

TEST(GoodScene, ChecksAndShippedScenesAreValid) {
  const auto dir = std::filesystem::temp_directory_path() / "pecm_bad_scenes";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "good.toml") << kGood;
  EXPECT_EQ(runPecm("check " + (dir / "good.toml").string()).code, 0);
  // Regions that touch left of the origin leave no gap (the gap check's tolerance is absolute).
  std::ofstream(dir / "negative.toml")
      << kRun + kDisc + matter("a", "[-1.0, -0.5]") + matter("b", "[-0.5, 0.0]");
  const Result negative = runPecm("check " + (dir / "negative.toml").string());
  EXPECT_EQ(negative.code, 0) << negative.output;
  int shipped = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(PECM_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    const Result r = runPecm("check " + entry.path().string());
    EXPECT_EQ(r.code, 0) << entry.path() << ": " << r.output;
    ++shipped;
  }
  EXPECT_GE(shipped, 12);
}

// Inputs that fuzzing found or that are built to stress the parser (tests/data/fuzz_regressions/,
// docs/stability.md): pecm check ends in 0 or in 2 with a message naming the file, never in a
// crash, a sanitizer report or an exception that is not bad input.
class FuzzRegression : public testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, CheckEndsInZeroOrBadInput) {
  const std::filesystem::path file = GetParam();
  const Result r = runPecm("check " + file.string());
  EXPECT_TRUE(r.code == 0 || r.code == 2) << r.code << ": " << r.output;
  if (r.code == 2) {
    EXPECT_NE(r.output.find(file.filename().string()), std::string::npos) << r.output;
  }
}

std::vector<std::string> fuzzRegressions() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(PECM_SOURCE_DIR) / "tests/data/fuzz_regressions")) {
    files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, testing::ValuesIn(fuzzRegressions()),
                         [](const auto& param) {
                           std::string name = std::filesystem::path(param.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace

namespace {

// An output folder that cannot be made (its parent is a file) is bad input too: exit 2 before
// anything is written.
TEST(BadOutput, AnUnwritableOutputFolderExitsWithTwo) {
  const auto dir = std::filesystem::temp_directory_path() / "pecm_bad_output";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "good.toml") << kGood;
  std::ofstream(dir / "a_file") << "not a folder\n";
  const auto out = dir / "a_file" / "results";
  const Result r = runPecm("run " + (dir / "good.toml").string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out " + out.string() + ": cannot write the output folder"),
            std::string::npos)
      << r.output;
}

}  // namespace
