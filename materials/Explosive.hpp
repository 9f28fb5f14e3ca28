#pragma once
// Explosive: a solid explosive, substantial matter that its detonation converts into another
// matter, its gaseous products (PECM principle 6: mass transfers between clouds). Ahead of the
// detonation front it is the unreacted solid of its own EOS. Program burn (module
// "program-burn", physics/burn/ProgramBurn.hpp): the front leaves the detonation point at
// `time` and runs at `speed` D through the explosive's initial (Lagrangian) positions X; a
// particle is lit at t_l = time + |X - point| / D, moves to the products matter at the end of
// the step that reaches t_l, and then receives the chemical energy `energy` (J/kg) over the burn
// width w (in smoothing lengths h0 = h_over_dx dx), that is over the burn time w / D.
//
// Usage (one [[matter]] table; the products are a matter of the scene, usually without region):
//   [[matter]]
//   name = "tnt"   class = "explosive"   region = { x = [0.0, 0.05] }   rho = 1630.0   e = 0.0
//   eos = { type = "linear-mie-gruneisen", c0 = 2390.0, gamma = 2.35 }   # the unreacted solid
//   detonation = { point = [0.0], speed = 6930.0, energy = 4.294e6, products = "tnt-products",
//                  width = 2.0, time = 0.0 }       # width (default 2 h0) and time optional
// speed = "chapman-jouguet" takes D_CJ of the products' EOS from the explosive's state (rho,
// p, e + energy): a prescribed D above it makes a weak detonation, below CJ pressure
// (framework/exact/ChapmanJouguet.hpp, docs/multiphysics.md).
#include <string>
#include <vector>

#include "framework/core/SubstantialMatter.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

class Explosive final : public SubstantialMatter {
 public:
  Explosive(const SceneNode& node, const BuildContext& context);
  std::string describe() const override;
  std::vector<std::string> sourceModules() const override { return {"program-burn"}; }

  const Point3& detonationPoint() const { return point_; }
  // D in m/s; 0 for speed = "chapman-jouguet" (the burn module computes D_CJ of the products).
  double detonationSpeed() const { return speed_; }
  double detonationTime() const { return time_; }    // s
  double burnWidth() const { return width_; }        // in smoothing lengths h0
  double chemicalEnergy() const { return energy_; }  // q, J/kg
  const std::string& productsName() const { return products_; }
  // The detonation table (for messages naming its keys).
  const SceneNode& detonationNode() const { return node_; }

 private:
  SceneNode node_;
  Point3 point_{0.0, 0.0, 0.0};
  double speed_ = 0.0;
  double time_ = 0.0;
  double width_ = 2.0;
  double energy_ = 0.0;
  std::string products_;
};

}  // namespace pecm
