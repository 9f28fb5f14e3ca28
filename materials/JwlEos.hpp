#pragma once
// JwlEos: the Jones-Wilkins-Lee equation of state of detonation products (Lee, Hornig & Kury
// 1968), a Mie-Grueneisen form with constant Grueneisen coefficient omega,
//   p = A (1 - omega / (R1 V)) exp(-R1 V) + B (1 - omega / (R2 V)) exp(-R2 V) + omega rho e,
// with V = rho0 / rho the volume relative to the unreacted explosive (rho0) and e the specific
// internal energy, the detonation energy included (e = E0 / rho0 in the unreacted state).
//   c^2 = dp/drho|_e + p / rho^2 dp/de|_rho  (the consistent sound speed)
// Chapman-Jouguet state: materials/ChapmanJouguet.hpp.
//
// Usage:  eos = { type = "jwl", A = 3.712e11, B = 3.231e9, R1 = 4.15, R2 = 0.95,
//                 omega = 0.30, rho0 = 1630.0 }        # TNT, Dobratz & Crawford (1985)
#include <memory>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

class JwlEos final : public Eos {
 public:
  struct Parameters {
    double A, B, R1, R2, omega, rho0;
  };
  explicit JwlEos(const Parameters& p) : q_(p) {}
  static std::unique_ptr<Eos> fromScene(const SceneNode& node, const BuildContext& context);

  std::string typeName() const override { return "jwl"; }
  std::string describe() const override;
  // The cold part p_ref(V) = p(rho, e = 0) and its derivative dp_ref/dV.
  double referencePressure(double rho) const;
  double referencePressureSlope(double rho) const;
  double pressure(double rho, double e) const override {
    return referencePressure(rho) + q_.omega * rho * e;
  }
  double soundSpeed(double rho, double e) const override;
  Derivatives pressureDerivatives(double rho, double e) const override {
    // dV/drho = -V / rho.
    const double v = q_.rho0 / rho;
    return {-referencePressureSlope(rho) * v / rho + q_.omega * e, q_.omega * rho};
  }
  double energyFromPressure(double rho, double p) const override {
    return (p - referencePressure(rho)) / (q_.omega * rho);
  }
  // c^2 = g + omega p_ref / rho + omega (1 + omega) e, g = -(V / rho) dp_ref/dV: c^2 = 0 at
  double minimumEnergy(double rho) const override;
  void minimumEnergies(std::span<const double> rho, std::span<double> eMin) const override {
    for (std::size_t i = 0; i < rho.size(); ++i) eMin[i] = minimumEnergy(rho[i]);
  }
  const Parameters& parameters() const { return q_; }

  double referenceDensity() const override { return q_.rho0; }

 private:
  Parameters q_;
};

}  // namespace pecm
