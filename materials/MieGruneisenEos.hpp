#pragma once
// The shock Mie-Grueneisen EOS of a metal about its Us-up Hugoniot (Us = c0 + s up), the form
// of the hydrocodes (Steinberg 1996, Meyers 1994 eq. 4.31), docs/solids.md:
//   eta = 1 - rho0 / rho (the volume strain), Gamma rho = Gamma0 rho0 (constant),
//   compression (rho >= rho0):
//     p_H = rho0 c0^2 eta / (1 - s eta)^2,  e_H = p_H eta / (2 rho0)   (the Hugoniot from
//     the reference state p = 0, e = 0, Rankine-Hugoniot with Us = c0 + s up),
//     p = p_H + Gamma0 rho0 (e - e_H) = p_H (1 - Gamma0 eta / 2) + Gamma0 rho0 e;
//   expansion (rho < rho0), the branch stated here: the linear form about rho0,
//     p = c0^2 (rho - rho0) + Gamma0 rho0 e,
//     the same value and slope dp/drho = c0^2 at rho0 as the compression branch.
// The Hugoniot's pole eta = 1/s (rho = rho0 s / (s - 1)) bounds the compression: at or beyond
// it the pressure and the sound speed are NaN, which stops a run with a message. The sound
// speed is the consistent one, c^2 = dp/drho|_e + p / rho^2 dp/de|_rho, NaN where c^2 < 0
// (minimumEnergy gives that bound).
//
// Usage:  eos = { type = "mie-gruneisen", c0 = 5328.0, s = 1.338, gamma0 = 2.0,
//                 rho0 = 2785.0 }               # optional: the matter's rho by default
// (aluminium 2024 of Steinberg 1996; copper: c0 = 3940, s = 1.489, gamma0 = 2.02, rho0 = 8930)
#include <cmath>
#include <limits>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

class MieGruneisenEos final : public Eos {
 public:
  MieGruneisenEos(double rho0, double c0, double s, double gamma0)
      : rho0_(rho0), c0_(c0), s_(s), gamma0_(gamma0) {}
  static std::unique_ptr<Eos> fromScene(const SceneNode& node, const BuildContext& context);

  std::string typeName() const override { return "mie-gruneisen"; }
  std::string describe() const override;
  double pressure(double rho, double e) const override {
    return reference(rho).p + gamma0_ * rho0_ * e;
  }
  double soundSpeed(double rho, double e) const override {
    const double c2 = consistentSoundSpeed2(rho, e);
    return c2 >= 0.0 ? std::sqrt(c2) : std::numeric_limits<double>::quiet_NaN();
  }
  Derivatives pressureDerivatives(double rho, double /*e*/) const override {
    return {reference(rho).dp, gamma0_ * rho0_};
  }
  double energyFromPressure(double rho, double p) const override {
    return (p - reference(rho).p) / (gamma0_ * rho0_);
  }
  // c^2 = f' + (f + Gamma0 rho0 e) Gamma0 rho0 / rho^2 = 0, f the reference pressure; without
  // thermal pressure (Gamma0 = 0) c^2 = f' > 0 at every admissible density.
  double minimumEnergy(double rho) const override {
    if (gamma0_ == 0.0) return -std::numeric_limits<double>::infinity();
    const Reference r = reference(rho);
    return -(r.dp * rho * rho / (gamma0_ * rho0_) + r.p) / (gamma0_ * rho0_);
  }
  double referenceDensity() const override { return rho0_; }

  // The state on the Hugoniot behind a shock of particle speed up into the reference state at
  // rest (Us = c0 + s up): rho = rho0 Us / (Us - up), p = rho0 Us up, e = up^2 / 2.
  struct ShockState {
    double rho, p, e, us;
  };
  ShockState hugoniot(double up) const {
    const double us = c0_ + s_ * up;
    return {rho0_ * us / (us - up), rho0_ * us * up, 0.5 * up * up, us};
  }

 private:
  // The pressure at e = 0 and its derivative in rho: p_H (1 - Gamma0 eta / 2) in
  // compression, c0^2 (rho - rho0) in expansion.
  struct Reference {
    double p, dp;
  };
  Reference reference(double rho) const {
    if (rho < rho0_) return {c0_ * c0_ * (rho - rho0_), c0_ * c0_};
    const double eta = 1.0 - rho0_ / rho;
    const double q = 1.0 - s_ * eta;
    if (!(q > 0.0)) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan};
    }
    const double k = rho0_ * c0_ * c0_;
    const double pH = k * eta / (q * q);
    const double dpH = k * (1.0 + s_ * eta) / (q * q * q);  // d p_H / d eta
    const double deta = rho0_ / (rho * rho);                // d eta / d rho
    return {pH * (1.0 - 0.5 * gamma0_ * eta),
            (dpH * (1.0 - 0.5 * gamma0_ * eta) - 0.5 * gamma0_ * pH) * deta};
  }

  double rho0_, c0_, s_, gamma0_;
};

}  // namespace pecm
