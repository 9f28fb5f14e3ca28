#pragma once
// Elastic-perfectly-plastic strength (von Mises, no hardening): a constant shear modulus G and a
// constant yield stress Y0 (Wilkins 1964), docs/solids.md. Y0 = 0 holds no deviatoric stress:
// the solid is then the fluid of its EOS.
//
// Usage:  strength = { model = "elastic-plastic", G = 2.76e10, Y0 = 2.9e8 }
#include <memory>

#include "framework/core/BuildContext.hpp"
#include "framework/core/StrengthModel.hpp"

namespace pecm {

class ElasticPlasticStrength final : public StrengthModel {
 public:
  ElasticPlasticStrength(double g, double y0) : g_(g), y0_(y0) {}
  static std::unique_ptr<StrengthModel> fromScene(const SceneNode& node, const BuildContext&);

  std::string typeName() const override { return "elastic-plastic"; }
  std::string describe() const override;
  double shearModulus(const StrengthState&) const override { return g_; }
  double yieldStress(const StrengthState&) const override { return y0_; }

 private:
  double g_, y0_;
};

}  // namespace pecm
