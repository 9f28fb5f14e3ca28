#include "framework/catalog/Catalog.hpp"
#include "framework/catalog/EosModule.hpp"

namespace pecm {

void registerFrameworkBuiltins(Catalog& catalog) {
  catalog.addModule("eos", "pressure and sound speed from each matter's EOS; state guard",
                    ModuleFactory::of<EosModule>());
  catalog.addModule("kinematics", "dx/dt = v", ModuleFactory::of<KinematicsModule>());
}

}  // namespace pecm
