// The scene key reference (framework/scene/KeyReference.hpp) against what the program reads:
// every key that building any scene of the tree with any method asks for, and every key name
// the sources ask a SceneNode for, has an entry; docs/scene-reference.md is the registry's
// Markdown; `pecm keys TABLE` prints one table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"
#include "tests/PecmCommand.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = PECM_SOURCE_DIR;

std::unique_ptr<pecm::Catalog> builtins() {
  auto catalog = std::make_unique<pecm::Catalog>();
  pecm::registerBuiltins(*catalog);
  return catalog;
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(KeyReference, EveryKeyABuildReadsIsDocumented) {
  const std::vector<std::string> methods = {
      "sph",    "sph-gradh", "gsph", "pecm", "pecm-literal", "pecm-consistent",
      "crksph", "rkpm",      "cspm", "msph"};
  std::set<std::pair<std::string, std::string>> missing;
  std::size_t builds = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    if (entry.path().stem().string().rfind("memory-", 0) == 0) continue;  // 1e6 particles
    bool built = false;
    for (const auto& method : methods) {
      auto document = pecm::SceneDocument::load(entry.path(), {"run.method=\"" + method + "\""});
      const auto owned = builtins();
      pecm::Catalog& catalog = *owned;
      try {
        pecm::Scene scene = pecm::Scene::parse(document);
        for (const auto& p : scene.plugins) catalog.loadPlugin(p, entry.path().parent_path(), "");
        pecm::RunOptions options;
        options.writeOutput = false;
        pecm::runScene(scene, catalog, options, /*run=*/false);
        built = true;
        ++builds;
      } catch (const pecm::InputError&) {
        continue;  // a method the scene refuses (an integrator it does not take)
      }
      for (const auto& [table, key] : document->askedKeys()) {
        if (catalog.keys().find(pecm::referenceTable(table), key).empty()) {
          missing.insert({pecm::referenceTable(table), key});
        }
      }
    }
    EXPECT_TRUE(built) << entry.path() << " builds with no method";
  }
  EXPECT_GT(builds, 200u);
  for (const auto& [table, key] : missing) {
    ADD_FAILURE() << "key '" << key << "' of table '" << table
                  << "' is read but not in the key reference";
  }
}

// Keys read in code paths that no scene of the tree reaches: every literal key name the sources
// ask a SceneNode for is a key of the reference (of some table).
TEST(KeyReference, EveryKeyNameInTheSourcesIsDocumented) {
  const auto catalog = builtins();
  std::set<std::string> documented;
  for (const auto& k : catalog->keys().all()) documented.insert(k.key);
  const std::regex call(
      R"([.>](?:number|positive|nonNegative|integer|boolean|string|choice|numbers|strings|stringOrStrings|table|optionalTable|tableArray|isTable)\(\s*"([A-Za-z_][A-Za-z_0-9]*)\")");
  std::size_t seen = 0;
  for (const char* folder : {"framework", "materials", "physics", "plugins"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kSource / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string text = fileText(entry.path());
      for (std::sregex_iterator m(text.begin(), text.end(), call), end; m != end; ++m) {
        ++seen;
        EXPECT_TRUE(documented.count((*m)[1].str()))
            << entry.path() << " reads key '" << (*m)[1] << "', which no entry documents";
      }
    }
  }
  EXPECT_GT(seen, 100u);
}

TEST(KeyReference, TheReferencePageIsTheRegistry) {
  const std::string page = fileText(kSource / "docs" / "scene-reference.md");
  EXPECT_EQ(page, builtins()->keys().markdown())
      << "docs/scene-reference.md is out of date: make scene-reference";
}

TEST(KeyReference, KeysOfOneTable) {
  auto r = pecm::test::runPecm("keys run");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[run]\n  t_end (number, s; default required"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("[discretization]"), std::string::npos) << r.output;
  r = pecm::test::runPecm("keys matter.0.eos");  // an index is N
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[matter.N.eos]"), std::string::npos) << r.output;
  r = pecm::test::runPecm("keys integrater");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'integrator'?"), std::string::npos) << r.output;
}

// A scene's option table of another method is checked as that method reads it: [pecm] under
// --method crksph (it went unchecked when PECM's module read the running method's table), and
// PECM's options are not keys of [crksph].
TEST(KeyReference, AnotherMethodsTableIsCheckedAsItsOwn) {
  const std::string sedov = (kSource / "scenes/2d/sedov.toml").string();
  auto r = pecm::test::runPecm("check " + sedov + " --method crksph --set pecm.bogus_key=1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown key 'pecm.bogus_key'"), std::string::npos) << r.output;
  r = pecm::test::runPecm("check " + sedov +
                          " --method crksph --set crksph.adjust_switch=\\\"always\\\"");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown key 'crksph.adjust_switch'"), std::string::npos) << r.output;
  r = pecm::test::runPecm("check " + sedov + " --method crksph");
  EXPECT_EQ(r.code, 0) << r.output;
}
