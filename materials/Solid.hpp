#pragma once
// Solid: a substantial matter with strength. Its EOS gives the pressure; its strength model
// (framework/core/StrengthModel.hpp: elastic-plastic, johnson-cook, steinberg-guinan, or a
// plugin's) gives the shear modulus and the yield stress that bound the deviatoric stress S of
// sigma = -p I + S (docs/solids.md). Strength and EOS are composed, not inherited.
//
// The methods do not carry the deviatoric stress yet: a scene with a solid is read and checked
// whole (every key, the EOS and the strength model), then refused with a message naming the
// matter (docs/solids.md, "Not built yet"); class "fluid" with the same EOS is its
// hydrodynamic limit.
//
// Usage:
//   [[matter]]
//   name = "plate"   class = "solid"   region = { x = [0.0, 0.01] }   rho = 2785.0   p = 0.0
//   eos = { type = "mie-gruneisen", c0 = 5328.0, s = 1.338, gamma0 = 2.0 }
//   strength = { model = "elastic-plastic", G = 2.76e10, Y0 = 2.9e8 }
#include <memory>

#include "framework/core/StrengthModel.hpp"
#include "framework/core/SubstantialMatter.hpp"

namespace pecm {

class Solid final : public SubstantialMatter {
 public:
  Solid(const SceneNode& node, const BuildContext& context);
  std::string describe() const override;
  const StrengthModel* strength() const override { return strength_.get(); }

 private:
  std::unique_ptr<StrengthModel> strength_;
};

}  // namespace pecm
