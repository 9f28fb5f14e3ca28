// Bad scenes: `pecm check` must exit with 2 and name the file, the key (with its line), and
// what would be valid. One table, one small scene per case.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

const std::string kRun = "[run]\nt_end = 1.0e-3\nmethod = \"sph\"\n";
const std::string kDisc = "[discretization]\ndx = 0.01\n";
std::string matter(const std::string& name, const std::string& x, const std::string& extra = "",
                   const std::string& eos = "{ type = \"ideal-gas\", gamma = 1.4 }") {
  return "[[matter]]\nname = \"" + name + "\"\nclass = \"fluid\"\nregion = { x = " + x +
         " }\nrho = 1.0\n" + (extra.empty() ? "p = 1.0\n" : extra) + "eos = " + eos + "\n";
}
const std::string kGood = kRun + kDisc + matter("a", "[0.0, 0.5]") + matter("b", "[0.5, 1.0]");

struct Case {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // substrings of the error message
  std::vector<std::string> extraArgs = {};
};

struct Result {
  int code;
  std::string output;
};

Result runPecm(const std::string& args) {
  const std::string cmd = std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

class BadScene : public testing::TestWithParam<Case> {};

TEST_P(BadScene, ExitsWithTwoAndNamesTheProblem) {
  const Case& c = GetParam();
  const auto dir = std::filesystem::temp_directory_path() / "pecm_bad_scenes";
  std::filesystem::create_directories(dir);
  const auto file = dir / (std::string(c.name) + ".toml");
  std::ofstream(file) << c.text;
  std::string args = "check " + file.string();
  for (const auto& a : c.extraArgs) args += " " + a;
  const Result r = runPecm(args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string()), std::string::npos) << "file not named: " << r.output;
  for (const auto& e : c.expected) {
    EXPECT_NE(r.output.find(e), std::string::npos) << "missing '" << e << "' in: " << r.output;
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadScene,
    testing::Values(
        Case{"syntax", "[run\nt_end = 1\n", {"TOML syntax error", ".toml:1:"}},
        Case{"unknown_key",
             replace(kGood, "t_end", "t_edn = 1.0\nt_end"),
             {".toml:2:", "unknown key 'run.t_edn'", "did you mean 't_end'?"}},
        Case{"wrong_type",
             replace(kGood, "t_end = 1.0e-3", "t_end = \"soon\""),
             {".toml:2:", "run.t_end: expected a number, got a string"}},
        Case{"negative_density",
             replace(kGood, "rho = 1.0", "rho = -1.0"),
             {".toml:10:", "matter[0].rho: must be > 0"}},
        Case{"gamma_le_one",
             replace(kGood, "gamma = 1.4", "gamma = 1.0"),
             {"matter[0].eos.gamma: must be > 1"}},
        Case{"empty_region",
             replace(kGood, "[0.0, 0.5]", "[0.5, 0.5]"),
             {"matter[0].region.x: empty region"}},
        Case{"overlap",
             replace(kGood, "[0.5, 1.0]", "[0.4, 1.0]"),
             {".toml:16:", "matter[1].region: overlaps the region of matter 'a'"}},
        Case{"unknown_class",
             replace(kGood, "\"fluid\"", "\"flud\""),
             {"matter[0].class", "unknown matter class 'flud'", "did you mean 'fluid'?",
              "Valid matter class names: fluid"}},
        Case{"unknown_eos",
             replace(kGood, "\"ideal-gas\"", "\"ideal_gas\""),
             {"matter[0].eos.type", "unknown EOS 'ideal_gas'", "ideal-gas, linear-mie-gruneisen"}},
        Case{"unknown_method",
             replace(kGood, "\"sph\"", "\"sphh\""),
             {".toml:3:", "unknown method 'sphh'", "did you mean 'sph'?", "Valid method names"}},
        Case{"missing_plugin",
             "plugins = [\"libnot_there.so\"]\n" + kGood,
             {".toml:1:", "plugins", "plugin 'libnot_there.so' not found", "PECM_PLUGIN_PATH"}},
        Case{"not_a_plugin",
             "plugins = [\"libpecm_materials.so\"]\n" + kGood,
             {"is not a pecm plugin"}},
        Case{"e_and_p",
             replace(kGood, "p = 1.0", "p = 1.0\ne = 2.5"),
             {"matter[0]", "exactly one of 'e' (J/kg) and 'p' (Pa)"}},
        Case{"missing_t_end",
             replace(kGood, "t_end = 1.0e-3\n", ""),
             {"missing required key 'run.t_end'"}},
        Case{"unknown_kernel",
             replace(kGood, "dx = 0.01", "dx = 0.01\nkernel = \"cubic\""),
             {"discretization.kernel: unknown kernel \"cubic\"", "cubic_spline"}},
        Case{"bad_dimension",
             replace(kGood, "method", "dimension = 4\nmethod"),
             {"run.dimension: must be 1, 2 or 3"}},
        Case{"unknown_boundary",
             kGood + "[boundary]\nx = \"mirror\"\n",
             {"boundary.x", "unknown boundary 'mirror'", "Valid boundary names"}},
        Case{"half_periodic",
             kGood + "[boundary]\nx = [\"periodic\", \"wall\"]\n",
             {"periodic must be set on both faces"}},
        Case{"cfl_too_large",
             kGood + "[integrator]\ncfl = 1.5\n",
             {"integrator.cfl: must be in (0, 1]"}},
        Case{"unknown_table",
             kGood + "[outptu]\nevery = 1.0\n",
             {"unknown key 'outptu'", "did you mean 'output'?"}},
        Case{"unknown_option", kGood, {"unknown key 'run.t_ned'"}, {"--set run.t_ned=1"}},
        Case{"bad_butcher_table",
             kGood + "[integrator]\ntable = \"rk5\"\n",
             {"integrator.table", "unknown Butcher table 'rk5'", "ssprk3"}}),
    [](const testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(GoodScene, ChecksAndShippedScenesAreValid) {
  const auto dir = std::filesystem::temp_directory_path() / "pecm_bad_scenes";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "good.toml") << kGood;
  EXPECT_EQ(runPecm("check " + (dir / "good.toml").string()).code, 0);
  for (const char* s : {"sod", "paper/ex1", "paper/ex2", "paper/ex3", "paper/ex4", "paper/ex5",
                        "paper/ex4-ideal", "paper/ex5-ideal"}) {
    const Result r = runPecm(std::string("check ") + PECM_SOURCE_DIR + "/scenes/" + s + ".toml");
    EXPECT_EQ(r.code, 0) << s << ": " << r.output;
  }
}

}  // namespace
