#include "materials/MaterialsBuiltins.hpp"

#include "materials/Explosive.hpp"
#include "materials/Fluid.hpp"
#include "materials/IdealGasEos.hpp"
#include "materials/JwlEos.hpp"
#include "materials/LinearMieGruneisenEos.hpp"
#include "materials/RayBeam.hpp"

namespace pecm {

void registerBuiltinMaterials(Catalog& catalog) {
  addMaterialKeys(catalog.keys());
  catalog.addMatterClass(
      "fluid", "substantial matter without strength: EOS, modularizing factors, cavitation",
      [](const SceneNode& node, const BuildContext& context) -> std::unique_ptr<Matter> {
        return std::make_unique<Fluid>(node, context);
      });
  catalog.addMatterClass(
      "explosive",
      "solid explosive that a program burn converts into its products matter, releasing its "
      "chemical energy",
      [](const SceneNode& node, const BuildContext& context) -> std::unique_ptr<Matter> {
        return std::make_unique<Explosive>(node, context);
      });
  catalog.addMatterClass(
      "ray-beam",
      "virtual matter: a collimated beam attenuated by dI/ds = -kappa_m rho I, heating the "
      "matter it crosses",
      [](const SceneNode& node, const BuildContext& context) -> std::unique_ptr<Matter> {
        return std::make_unique<RayBeam>(node, context);
      });
  catalog.addEos("ideal-gas", "p = (gamma - 1) rho e", &IdealGasEos::fromScene);
  catalog.addEos("jwl",
                 "detonation products, p = A (1 - w/(R1 V)) e^(-R1 V) + B (1 - w/(R2 V)) "
                 "e^(-R2 V) + w rho e",
                 &JwlEos::fromScene);
  catalog.addEos("linear-mie-gruneisen", "p = c0^2 (rho - rho0) + (gamma - 1) rho e",
                 &LinearMieGruneisenEos::fromScene);
}

}  // namespace pecm
