#pragma once
// The per-run catalog of extension points: matter classes, EOS, strength models, methods,
// physics modules and boundaries, each a Registry of named factories. Built-ins are added by one
// registration function per library; shared-library plugins are loaded with Boost.DLL and call
// pecm_plugin_register (see PluginApi.hpp).
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "framework/catalog/Registry.hpp"
#include "framework/core/BuildContext.hpp"
#include "framework/core/Eos.hpp"
#include "framework/core/Matter.hpp"
#include "framework/core/StrengthModel.hpp"
#include "framework/module/Boundary.hpp"
#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "framework/scene/KeyReference.hpp"

namespace pecm {

class Catalog;

// The matter-building context whose makeEos looks the EOS type up in `catalog`.
BuildContext buildContext(const Catalog& catalog, int dimension);

// One factory per dimension for dimension-templated products (modules, boundaries).
template <template <int> class Product, template <int> class Arg>
struct PerDimension {
  template <int D>
  using Fn = std::function<std::unique_ptr<Product<D>>(const Arg<D>&)>;
  Fn<1> d1;
  Fn<2> d2;
  Fn<3> d3;
  template <int D>
  const Fn<D>& get() const {
    if constexpr (D == 1)
      return d1;
    else if constexpr (D == 2)
      return d2;
    else
      return d3;
  }
  // Factories for a class template Impl<D> constructible from Arg<D>.
  template <template <int> class Impl>
  static PerDimension of() {
    return {[](const Arg<1>& a) { return std::make_unique<Impl<1>>(a); },
            [](const Arg<2>& a) { return std::make_unique<Impl<2>>(a); },
            [](const Arg<3>& a) { return std::make_unique<Impl<3>>(a); }};
  }
};

using MatterFactory = std::function<std::unique_ptr<Matter>(const SceneNode&, const BuildContext&)>;
using EosFactory = std::function<std::unique_ptr<Eos>(const SceneNode&, const BuildContext&)>;
using StrengthFactory =
    std::function<std::unique_ptr<StrengthModel>(const SceneNode&, const BuildContext&)>;
// A method names the modules of its right-hand side, in order.
using MethodFactory = std::function<std::vector<std::string>(const MethodRequirements&)>;
using ModuleFactory = PerDimension<PhysicsModule, RunSetup>;
using BoundaryFactory = PerDimension<Boundary, BoundarySetup>;

class Catalog {
 public:
  Catalog();
  ~Catalog();
  Catalog(const Catalog&) = delete;
  Catalog& operator=(const Catalog&) = delete;

  void addMatterClass(std::string name, std::string description, MatterFactory f);
  void addEos(std::string name, std::string description, EosFactory f);
  void addStrength(std::string name, std::string description, StrengthFactory f);
  void addMethod(std::string name, std::string description, MethodFactory f,
                 MethodNeeds needs = {});
  void addModule(std::string name, std::string description, ModuleFactory f);
  void addBoundary(std::string name, std::string description, BoundaryFactory f);
  // A module class template that names itself (static constexpr const char* kName): the name
  // is declared once, in the class, and methods list it as Impl<1>::kName.
  template <template <int> class Impl>
  void addModule(std::string description) {
    addModule(Impl<1>::kName, std::move(description), ModuleFactory::of<Impl>());
  }
  // A derived per-particle field (framework/module/Fields.hpp) that this run's modules may
  // write and read, found by name through RunSetup::fields.
  Field addField(std::string name, std::string description);
  const FieldRegistry& fields() const { return fields_; }

  const Registry<MatterFactory>& matterClasses() const { return matters_; }
  const Registry<EosFactory>& eos() const { return eos_; }
  const Registry<StrengthFactory>& strengthModels() const { return strength_; }
  const Registry<MethodFactory>& methods() const { return methods_; }
  // What the method presupposes (an unknown name: nothing; the registry reports it).
  MethodNeeds methodNeeds(const std::string& method) const;
  const Registry<ModuleFactory>& modules() const { return modules_; }
  const Registry<BoundaryFactory>& boundaries() const { return boundaries_; }
  // The scene keys of everything registered (docs/scene-reference.md): each factory's owner
  // adds the keys it reads, a plugin too.
  KeyReference& keys() { return keys_; }
  const KeyReference& keys() const { return keys_; }

  // Loads a plugin by file name or path. Relative names are searched in `sceneDir`, then in
  // each directory of PECM_PLUGIN_PATH, then in the build's plugin directory; "name" also
  // matches "libname.so" and "name.so". `where` prefixes errors (file:line: key).
  void loadPlugin(const std::string& spec, const std::filesystem::path& sceneDir,
                  const std::string& where);

  struct PluginInfo {
    std::filesystem::path file;
    std::vector<std::string> registered;
  };
  const std::vector<PluginInfo>& plugins() const { return plugins_; }

 private:
  std::string origin() const { return origin_; }
  void note(const std::string& kind, const std::string& name);

  // Declared first so that libraries are unloaded after every factory they registered.
  std::vector<boost::dll::shared_library> libraries_;
  std::vector<PluginInfo> plugins_;
  std::string origin_ = "built-in";
  Registry<MatterFactory> matters_{"matter class"};
  Registry<EosFactory> eos_{"EOS"};
  Registry<StrengthFactory> strength_{"strength model"};
  Registry<MethodFactory> methods_{"method"};
  std::map<std::string, MethodNeeds> methodNeeds_;
  Registry<ModuleFactory> modules_{"module"};
  Registry<BoundaryFactory> boundaries_{"boundary"};
  KeyReference keys_;
  FieldRegistry fields_;
};

// Registers the framework's own modules (eos, kinematics); the boundaries are physics'
// (registerBuiltinPhysics, physics/PhysicsBuiltins.hpp).
void registerFrameworkBuiltins(Catalog& catalog);

}  // namespace pecm
