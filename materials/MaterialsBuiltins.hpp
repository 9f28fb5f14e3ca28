#pragma once
#include "framework/catalog/Catalog.hpp"

namespace pecm {

// Registers the built-in matter classes and EOS.
void registerBuiltinMaterials(Catalog& catalog);

}  // namespace pecm
