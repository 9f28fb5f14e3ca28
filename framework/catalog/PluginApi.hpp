#pragma once
// The entry point of a pecm plugin (after LAMMPS' lammpsplugin_init): a shared library exports
//   PECM_PLUGIN_ENTRY { ...register into api->catalog...; return 0; }
// and is named in a scene's `plugins = ["libmyplugin.so"]` or found on PECM_PLUGIN_PATH.
// A plugin compiled against another ABI version is refused.
#include "framework/catalog/Catalog.hpp"

namespace pecm {

inline constexpr int kPluginAbiVersion = 5;

struct PluginApi {
  int abiVersion;
  Catalog* catalog;
};

}  // namespace pecm

#define PECM_PLUGIN_ENTRY \
  extern "C" __attribute__((visibility("default"))) int pecm_plugin_register(pecm::PluginApi* api)
