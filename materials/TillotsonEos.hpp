#pragma once
// The Tillotson EOS (Tillotson 1962, General Atomic GA-3216; Melosh 1989, Impact Cratering,
// appendix II; Benz & Asphaug 1999, Icarus 142, eqs. 8-10), for hypervelocity impact: with
// eta = rho / rho0, mu = eta - 1 and w = e / (E0 eta^2) + 1,
//   compressed (rho >= rho0), and expanded while cold (e <= E_iv):
//     p_c = (a + b / w) rho e + A mu + B mu^2,
//   expanded and hot (rho < rho0, e >= E_cv), z = 1/eta - 1:
//     p_e = a rho e + [b rho e / w + A mu exp(-beta z)] exp(-alpha z^2),
//   expanded in between: p = ((e - E_iv) p_e + (E_cv - e) p_c) / (E_cv - E_iv)
// (continuous in e; its derivatives jump at E_iv and E_cv). The sound speed is the consistent
// one, c^2 = dp/drho|_e + p / rho^2 dp/de|_rho, from exact derivatives of each branch, NaN
// where c^2 < 0: a cold, strongly expanded state (granite at e = 0 below 0.737 rho0), and every
// state with w <= 0 (e <= -E0 eta^2, where the form diverges; its pressure is -infinity
// there). minimumEnergy is the energy where c^2 = 0, found by bisection (one sign change
// along e at each density: docs/solids.md).
//
// Usage (granite, Benz & Asphaug 1999):
//   eos = { type = "tillotson", a = 0.5, b = 1.3, A = 1.8e10, B = 1.8e10, E0 = 1.6e7,
//           E_iv = 3.5e6, E_cv = 1.8e7, alpha = 5.0, beta = 5.0,
//           rho0 = 2680.0 }   # optional: the matter's rho by default
#include <memory>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

class TillotsonEos final : public Eos {
 public:
  struct Parameters {
    double rho0, a, b, A, B, E0, Eiv, Ecv, alpha, beta;
  };
  explicit TillotsonEos(const Parameters& p) : q_(p) {}
  static std::unique_ptr<Eos> fromScene(const SceneNode& node, const BuildContext& context);

  std::string typeName() const override { return "tillotson"; }
  std::string describe() const override;
  double pressure(double rho, double e) const override { return state(rho, e).p; }
  double soundSpeed(double rho, double e) const override;
  Derivatives pressureDerivatives(double rho, double e) const override {
    const State s = state(rho, e);
    return {s.dRho, s.dE};
  }
  double energyFromPressure(double rho, double p) const override;
  double minimumEnergy(double rho) const override;
  double referenceDensity() const override { return q_.rho0; }

 private:
  // The pressure and its derivatives at constant e (dRho) and at constant rho (dE).
  struct State {
    double p, dRho, dE;
  };
  State state(double rho, double e) const;
  State compressed(double rho, double e) const;
  State expanded(double rho, double e) const;
  // The energy below which the form diverges at density rho (w = 0).
  double energyPole(double rho) const {
    const double eta = rho / q_.rho0;
    return -q_.E0 * eta * eta;
  }
  Parameters q_;
};

}  // namespace pecm
