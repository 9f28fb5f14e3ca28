#include "framework/catalog/Catalog.hpp"

#include <cstdlib>
#include <sstream>

#include <boost/dll/import.hpp>

#include "framework/catalog/PluginApi.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

BuildContext buildContext(const Catalog& catalog, int dimension) {
  BuildContext context;
  context.dimension = dimension;
  context.makeEos = [&catalog](const SceneNode& eos, const BuildContext& c) {
    const std::string type = eos.string("type");
    return catalog.eos().at(type, eos.location("type") + ": " + eos.keyPath("type")).create(eos, c);
  };
  context.makeStrength = [&catalog](const SceneNode& strength, const BuildContext& c) {
    const std::string model = strength.string("model");
    return catalog.strengthModels()
        .at(model, strength.location("model") + ": " + strength.keyPath("model"))
        .create(strength, c);
  };
  return context;
}

Catalog::Catalog() = default;

Catalog::~Catalog() {
  // Factories may hold code from plugins: destroy them before the libraries are unloaded.
  matters_ = Registry<MatterFactory>("matter class");
  eos_ = Registry<EosFactory>("EOS");
  strength_ = Registry<StrengthFactory>("strength model");
  methods_ = Registry<MethodFactory>("method");
  modules_ = Registry<ModuleFactory>("module");
  boundaries_ = Registry<BoundaryFactory>("boundary");
}

void Catalog::note(const std::string& kind, const std::string& name) {
  if (origin_ != "built-in" && !plugins_.empty())
    plugins_.back().registered.push_back(kind + " " + name);
}

void Catalog::addMatterClass(std::string name, std::string description, MatterFactory f) {
  note("matter class", name);
  matters_.add(std::move(name), std::move(description), std::move(f), origin_);
}
void Catalog::addEos(std::string name, std::string description, EosFactory f) {
  note("EOS", name);
  eos_.add(std::move(name), std::move(description), std::move(f), origin_);
}
void Catalog::addStrength(std::string name, std::string description, StrengthFactory f) {
  note("strength model", name);
  strength_.add(std::move(name), std::move(description), std::move(f), origin_);
}
void Catalog::addMethod(std::string name, std::string description, MethodFactory f,
                        MethodNeeds needs) {
  note("method", name);
  const std::string key = name;
  methods_.add(std::move(name), std::move(description), std::move(f), origin_);
  methodNeeds_[key] = needs;  // after add: a duplicate name throws there
}
MethodNeeds Catalog::methodNeeds(const std::string& method) const {
  const auto it = methodNeeds_.find(method);
  return it == methodNeeds_.end() ? MethodNeeds{} : it->second;
}
void Catalog::addModule(std::string name, std::string description, ModuleFactory f) {
  note("module", name);
  modules_.add(std::move(name), std::move(description), std::move(f), origin_);
}
Field Catalog::addField(std::string name, std::string description) {
  note("field", name);
  return fields_.add(name, description);
}

void Catalog::addBoundary(std::string name, std::string description, BoundaryFactory f) {
  note("boundary", name);
  boundaries_.add(std::move(name), std::move(description), std::move(f), origin_);
}

namespace {

std::vector<std::filesystem::path> searchPath(const std::filesystem::path& sceneDir) {
  std::vector<std::filesystem::path> dirs{sceneDir};
  if (const char* env = std::getenv("PECM_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string dir;
    while (std::getline(s, dir, ':')) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  dirs.emplace_back(PECM_PLUGIN_DIR);
  return dirs;
}

}  // namespace

void Catalog::loadPlugin(const std::string& spec, const std::filesystem::path& sceneDir,
                         const std::string& where) {
  namespace fs = std::filesystem;
  std::vector<std::string> names{spec};
  if (fs::path(spec).extension() != ".so") {
    names.push_back("lib" + spec + ".so");
    names.push_back(spec + ".so");
  }
  fs::path found;
  std::vector<fs::path> tried;
  if (fs::path(spec).is_absolute()) {
    tried.emplace_back(spec);
    if (fs::exists(spec)) found = spec;
  } else {
    for (const auto& dir : searchPath(sceneDir)) {
      for (const auto& n : names) {
        tried.push_back(dir / n);
        if (found.empty() && fs::is_regular_file(dir / n)) found = dir / n;
      }
    }
  }
  if (found.empty()) {
    std::string list;
    for (const auto& t : tried) list += "\n  " + t.string();
    throw InputError(where + ": plugin '" + spec + "' not found; looked for:" + list +
                     "\n(set PECM_PLUGIN_PATH to the directory that holds it)");
  }
  found = fs::canonical(found);
  for (const auto& p : plugins_) {
    if (p.file == found) return;
  }
  boost::dll::shared_library lib;
  try {
    lib.load(found.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_global);
  } catch (const std::exception& e) {
    throw InputError(where + ": cannot load plugin '" + found.string() + "': " + e.what());
  }
  if (!lib.has("pecm_plugin_register")) {
    throw InputError(where + ": '" + found.string() +
                     "' is not a pecm plugin (it exports no pecm_plugin_register)");
  }
  auto entry = lib.get<int(PluginApi*)>("pecm_plugin_register");
  plugins_.push_back({found, {}});
  libraries_.push_back(std::move(lib));
  origin_ = found.string();
  PluginApi api{kPluginAbiVersion, this};
  int status = 0;
  try {
    status = entry(&api);
  } catch (const std::exception& e) {
    origin_ = "built-in";
    throw InputError(where + ": plugin '" + found.string() + "' failed to register: " + e.what());
  }
  origin_ = "built-in";
  if (status != 0) {
    throw InputError(where + ": plugin '" + found.string() + "' refused to register (status " +
                     std::to_string(status) + "; built for another pecm plugin ABI? this is " +
                     std::to_string(kPluginAbiVersion) + ")");
  }
}

}  // namespace pecm
