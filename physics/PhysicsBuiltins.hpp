#pragma once
#include "framework/catalog/Catalog.hpp"

namespace pecm {

// Registers the built-in methods, physics modules and boundaries.
void registerBuiltinPhysics(Catalog& catalog);
// The scene keys of the built-in methods' option tables, modules and boundaries
// (PhysicsKeys.cpp).
void addPhysicsKeys(KeyReference& keys);

}  // namespace pecm

namespace pecm {

// Registers everything built in: framework modules, materials, methods, modules, boundaries.
void registerBuiltins(Catalog& catalog);

}  // namespace pecm
