#pragma once
// What a matter or EOS factory gets besides its scene table: the dimension, the zone's
// reference density, and the way to build a nested EOS or strength table. The run layer fills
// makeEos from its catalog's EOS registry, so that the core layer builds matters without knowing
// the catalog (docs/architecture.md: core sits below module and catalog).
#include <functional>
#include <memory>

namespace pecm {

class Eos;
class SceneNode;
class StrengthModel;

struct BuildContext {
  int dimension = 1;
  double referenceDensity = 0.0;  // the zone's initial density (rho0 of a Mie-Grueneisen EOS)
  // Builds the EOS of an `eos = { type = "...", ... }` table with this context (whose
  // referenceDensity is the matter's); throws InputError naming the table's `type` key for an
  // unknown type.
  std::function<std::unique_ptr<Eos>(const SceneNode& eos, const BuildContext& context)> makeEos;
  // The same for a solid's `strength = { model = "...", ... }` table (the `model` key).
  std::function<std::unique_ptr<StrengthModel>(const SceneNode& strength,
                                               const BuildContext& context)>
      makeStrength;
};

}  // namespace pecm
