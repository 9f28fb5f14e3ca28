#include "framework/catalog/Catalog.hpp"
#include "framework/catalog/EosModule.hpp"

namespace pecm {

void registerFrameworkBuiltins(Catalog& catalog) {
  catalog.addModule<EosModule>("pressure and sound speed from each matter's EOS; state guard");
  catalog.addModule<KinematicsModule>("dx/dt = v");
  addSceneKeys(catalog.keys());
}

}  // namespace pecm
