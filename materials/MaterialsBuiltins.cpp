#include "materials/MaterialsBuiltins.hpp"

#include "materials/ElasticPlasticStrength.hpp"
#include "materials/Explosive.hpp"
#include "materials/Fluid.hpp"
#include "materials/IdealGasEos.hpp"
#include "materials/JohnsonCookStrength.hpp"
#include "materials/JwlEos.hpp"
#include "materials/LinearMieGruneisenEos.hpp"
#include "materials/MieGruneisenEos.hpp"
#include "materials/RayBeam.hpp"
#include "materials/Solid.hpp"
#include "materials/SteinbergGuinanStrength.hpp"
#include "materials/TillotsonEos.hpp"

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
      "solid",
      "substantial matter with strength: EOS and a strength model (shear modulus, yield "
      "stress); read and checked, not yet run",
      [](const SceneNode& node, const BuildContext& context) -> std::unique_ptr<Matter> {
        return std::make_unique<Solid>(node, context);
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
  catalog.addEos("mie-gruneisen",
                 "shock Mie-Grueneisen about the Us = c0 + s up Hugoniot, Gamma rho = Gamma0 rho0 "
                 "(metals)",
                 &MieGruneisenEos::fromScene);
  catalog.addEos("tillotson",
                 "Tillotson (1962): compressed, expanded-hot and interpolated branches, for "
                 "hypervelocity impact",
                 &TillotsonEos::fromScene);
  catalog.addStrength("elastic-plastic",
                      "elastic-perfectly-plastic: constant G and von Mises yield stress Y0",
                      &ElasticPlasticStrength::fromScene);
  catalog.addStrength("johnson-cook",
                      "Y = (A + B eps_p^n)(1 + C ln eps_dot*)(1 - T*^m), constant G (Johnson & "
                      "Cook 1983)",
                      &JohnsonCookStrength::fromScene);
  catalog.addStrength("steinberg-guinan",
                      "G and Y with pressure hardening, thermal softening and melt (Steinberg, "
                      "Cochran & Guinan 1980)",
                      &SteinbergGuinanStrength::fromScene);
}

}  // namespace pecm
