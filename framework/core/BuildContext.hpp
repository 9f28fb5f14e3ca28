#pragma once
// What a matter or EOS factory gets besides its scene table: the dimension, the zone's
// reference density, and the way to build a nested EOS table. The run layer fills makeEos from
// its catalog's EOS registry, so that the core layer builds matters without knowing the
// catalog (docs/architecture.md: core sits below module and catalog).
#include <functional>
#include <memory>

namespace pecm {

class Eos;
class SceneNode;

struct BuildContext {
  int dimension = 1;
  double referenceDensity = 0.0;  // the zone's initial density (rho0 of a Mie-Grueneisen EOS)
  // Builds the EOS of an `eos = { type = "...", ... }` table with this context (whose
  // referenceDensity is the matter's); throws InputError naming the table's `type` key for an
  // unknown type.
  std::function<std::unique_ptr<Eos>(const SceneNode& eos, const BuildContext& context)> makeEos;
};

}  // namespace pecm
