#pragma once
// Test helper: a scene file of the source tree (path relative to it) with --set style overrides,
// parsed, with the built-in catalog; and a run of it that writes no output.
#include <string>
#include <vector>

#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

namespace pecm::test {

struct SourceScene {
  Catalog catalog;
  Scene scene;
  explicit SourceScene(const std::string& file, std::vector<std::string> overrides = {})
      : scene(Scene::parse(
            SceneDocument::load(std::string(PECM_SOURCE_DIR) + "/" + file, overrides))) {
    registerBuiltins(catalog);
  }
};

template <int D>
RunSummary runWithoutOutput(Simulation<D>& simulation) {
  RunOptions options;
  options.writeOutput = false;
  return simulation.run(options);
}

inline RunSummary runWithoutOutput(const std::string& file, std::vector<std::string> overrides) {
  SourceScene s(file, std::move(overrides));
  Simulation<1> simulation(s.scene, s.catalog);
  return runWithoutOutput(simulation);
}

}  // namespace pecm::test
