#include "framework/run/Version.hpp"

#include "PecmVersion.inc"

namespace pecm {

const char* programVersion() {
  return PECM_PROGRAM_VERSION;
}

const char* buildFlags() {
  return PECM_BUILD_FLAGS;
}

}  // namespace pecm
