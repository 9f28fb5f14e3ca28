#pragma once
// The paper's linear Mie-Grueneisen form (Ma & Zhao 2017, Table 2):
//   p = c0^2 (rho - rho0) + (gamma - 1) rho e,
// with rho0 the zone's initial density unless given. Sound speed options:
//   "consistent" (default): c^2 = dp/drho|_e + p/rho^2 dp/de|_rho = c0^2 + (gamma - 1)(e + p/rho),
//                           Table 2's formula for the left zones of examples 4 and 5;
//   "gamma-law":            c^2 = gamma (gamma - 1) e, Table 2's formula for the right zones.
// Where c^2 < 0 (strong expansion, rho < rho0 (gamma - 1) / gamma at e = 0) the EOS is not
// hyperbolic and soundSpeed returns NaN, which stops the run with a message.
//
// Usage:  eos = { type = "linear-mie-gruneisen", c0 = 1290.0, gamma = 5.0,
//                 rho0 = 15750.0,               # optional: the zone's rho by default
//                 sound_speed = "consistent" }  # or "gamma-law"
#include <limits>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

class LinearMieGruneisenEos final : public Eos {
 public:
  enum class SoundSpeed { Consistent, GammaLaw };
  LinearMieGruneisenEos(double c0, double gamma, double rho0, SoundSpeed option)
      : c0_(c0), gamma_(gamma), rho0_(rho0), option_(option) {}
  static std::unique_ptr<Eos> fromScene(const SceneNode& node, const BuildContext& context);

  std::string typeName() const override { return "linear-mie-gruneisen"; }
  std::string describe() const override;
  double pressure(double rho, double e) const override {
    return c0_ * c0_ * (rho - rho0_) + (gamma_ - 1.0) * rho * e;
  }
  double soundSpeed(double rho, double e) const override;
  Derivatives pressureDerivatives(double rho, double e) const override {
    return {c0_ * c0_ + (gamma_ - 1.0) * e, (gamma_ - 1.0) * rho};
  }
  double energyFromPressure(double rho, double p) const override {
    return (p - c0_ * c0_ * (rho - rho0_)) / ((gamma_ - 1.0) * rho);
  }
  // c^2 = 0: consistent c^2 = c0^2 (1 + (gamma - 1)(1 - rho0/rho)) + gamma (gamma - 1) e;
  // gamma-law c^2 = gamma (gamma - 1) e.
  double minimumEnergy(double rho) const override {
    if (option_ == SoundSpeed::GammaLaw) return 0.0;
    if (gamma_ == 1.0) return -std::numeric_limits<double>::infinity();  // c^2 = c0^2 always
    return -c0_ * c0_ * (1.0 + (gamma_ - 1.0) * (1.0 - rho0_ / rho)) / (gamma_ * (gamma_ - 1.0));
  }
  void minimumEnergies(std::span<const double> rho, std::span<double> eMin) const override {
    for (std::size_t i = 0; i < rho.size(); ++i) eMin[i] = minimumEnergy(rho[i]);
  }

  double referenceDensity() const override { return rho0_; }

 private:
  double c0_, gamma_, rho0_;
  SoundSpeed option_;
};

}  // namespace pecm
