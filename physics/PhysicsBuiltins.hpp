#pragma once
#include "framework/catalog/Catalog.hpp"

namespace pecm {

// Registers the built-in methods, physics modules and boundaries.
void registerBuiltinPhysics(Catalog& catalog);

}  // namespace pecm

namespace pecm {

// Registers everything built in: framework modules, materials, methods, modules, boundaries.
void registerBuiltins(Catalog& catalog);

}  // namespace pecm
