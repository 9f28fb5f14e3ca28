#pragma once
// The entry point of a pecm plugin (after LAMMPS' lammpsplugin_init): a shared library exports
//   PECM_PLUGIN_ENTRY { ...register into api->catalog...; return 0; }
// and is named in a scene's `plugins = ["libmyplugin.so"]` or found on PECM_PLUGIN_PATH.
// A plugin compiled against another ABI version is refused.
//
// The contract:
// MUST
//   - compare api->abiVersion with kPluginAbiVersion and return non-zero on a mismatch
//     (the host then reports the file as built for another ABI);
//   - register only through api->catalog, each entry under a name no other entry of its kind
//     has (a duplicate is an error naming both origins), with a one-line description;
//   - return 0 on success, non-zero on failure (nothing it registered is used then);
//   - keep every registered factory valid while the library is loaded (the catalog unloads
//     the library after the last factory is gone).
// OPTIONAL
//   - matter classes (addMatterClass), EOS (addEos), strength models (addStrength), methods
//     (addMethod), physics modules
//     (addModule<Impl>, see framework/module/PhysicsModule.hpp for a module's contract),
//     boundaries (addBoundary) and derived fields (addField: a name its modules look up
//     through RunSetup::fields).
// Threading: the entry point runs once, on the loading thread, before any run starts.
#include "framework/catalog/Catalog.hpp"

namespace pecm {

inline constexpr int kPluginAbiVersion = 10;  // 10: strength models in the catalog

struct PluginApi {
  int abiVersion;
  Catalog* catalog;
};

}  // namespace pecm

#define PECM_PLUGIN_ENTRY \
  extern "C" __attribute__((visibility("default"))) int pecm_plugin_register(pecm::PluginApi* api)
