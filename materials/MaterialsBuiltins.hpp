#pragma once
#include "framework/catalog/Catalog.hpp"

namespace pecm {

// Registers the built-in matter classes and EOS.
void registerBuiltinMaterials(Catalog& catalog);
// The scene keys of the built-in matter classes and EOS (MaterialsKeys.cpp).
void addMaterialKeys(KeyReference& keys);

}  // namespace pecm
