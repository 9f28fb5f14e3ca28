// libFuzzer target for the scene parser and validator: the input is a scene file's text, parsed
// (toml++), read (Scene::parse) and validated by building the run without running it, as
// `pecm check` does. Bad input must end in InputError (exit 2); any other exception, a crash or
// a sanitizer report is a bug. Plugins are not loaded (a fuzzed path could name any library),
// and the run is capped at 20000 particles so that a small dx costs no time. toml++'s own
// assertions are off, as in the library pecm links (CMakeLists.txt: PECM_FUZZ).
//   make fuzz [FUZZ_SECONDS=300]
#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/base/Errors.hpp"
#include "framework/catalog/Catalog.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

namespace {

const pecm::Catalog& catalog() {
  static const pecm::Catalog* const c = [] {
    auto* built = new pecm::Catalog;  // lives as long as the process
    pecm::registerBuiltins(*built);
    return built;
  }();
  return *c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto document =
        pecm::SceneDocument::fromString(text, "fuzz.toml", {"discretization.max_particles=20000"});
    const pecm::Scene scene = pecm::Scene::parse(document);
    pecm::RunOptions options;
    options.writeOutput = false;
    pecm::runScene(scene, catalog(), options, /*run=*/false);  // also checks for unknown keys
  } catch (const pecm::InputError&) {
    // Bad input, reported as such: the expected outcome for most inputs.
  }
  return 0;
}
