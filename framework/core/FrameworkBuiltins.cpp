#include "framework/core/Catalog.hpp"
#include "framework/run/EosModule.hpp"

namespace pecm {

void registerFrameworkBuiltins(Catalog& catalog) {
  catalog.addModule("eos", "pressure and sound speed from each matter's EOS; state guard",
                    ModuleFactory::of<EosModule>());
  catalog.addModule("kinematics", "dx/dt = v", ModuleFactory::of<KinematicsModule>());
}

}  // namespace pecm
