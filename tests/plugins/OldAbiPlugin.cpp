// Test fixture: a plugin built against an older plugin ABI (version 1). It registers nothing and
// refuses a host of any other version, as a plugin compiled against that older header would;
// the host must report it as bad input naming both versions (tests/data/bad_scenes/).
#include "framework/catalog/PluginApi.hpp"

namespace {
constexpr int kBuiltForAbi = 1;
static_assert(kBuiltForAbi != pecm::kPluginAbiVersion);
}  // namespace

PECM_PLUGIN_ENTRY {
  return api->abiVersion == kBuiltForAbi ? 0 : 1;
}
