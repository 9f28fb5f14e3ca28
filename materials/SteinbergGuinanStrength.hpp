#pragma once
// Steinberg-Guinan strength (Steinberg, Cochran & Guinan 1980, J. Appl. Phys. 51, 1498), for
// metals at high strain rate, eta = rho / rho0, T = T0 + e / c_v (T0 = 300 K, the model's
// reference):
//   G = G0 [1 + A p eta^(-1/3) - h (T - T0)],   A = G'p / G0,  h = -G'T / G0,
//   Y = min(Y0 [1 + beta (eps_p + eps_i)]^n, Y_max) [1 + A p eta^(-1/3) - h (T - T0)]
// (the yield stress scales with G, the paper's Y'p / Y0 = G'p / G0), both 0 from the melt
// temperature T_m = T_m0 exp(2 a (1 - 1/eta)) eta^(2 (Gamma0 - a - 1/3)) (the modified
// Lindemann law) and where the bracket is negative.
//
// Usage (copper, Steinberg 1996 table):
//   strength = { model = "steinberg-guinan", G0 = 4.77e10, Y0 = 1.2e8, Y_max = 6.4e8,
//                beta = 36.0, n = 0.45, dG_dp = 1.35, dG_dT = -1.798e7, t_melt0 = 1790.0,
//                a = 1.5, gamma0 = 2.02, cv = 383.0,
//                eps_i = 0.0, rho0 = 8930.0, t0 = 300.0 }   # optional: eps_i 0, the matter's
//                                                        # rho, 300 K
#include <memory>

#include "framework/core/BuildContext.hpp"
#include "framework/core/StrengthModel.hpp"

namespace pecm {

class SteinbergGuinanStrength final : public StrengthModel {
 public:
  struct Parameters {
    double G0, Y0, Ymax, beta, n, dGdp, dGdT, tMelt0, a, gamma0, cv, rho0;
    double epsI = 0.0, t0 = 300.0;
  };
  explicit SteinbergGuinanStrength(const Parameters& p) : q_(p) {}
  static std::unique_ptr<StrengthModel> fromScene(const SceneNode& node, const BuildContext&);

  std::string typeName() const override { return "steinberg-guinan"; }
  std::string describe() const override;
  double shearModulus(const StrengthState& s) const override { return q_.G0 * softening(s); }
  double yieldStress(const StrengthState& s) const override;
  double temperature(double e) const override { return q_.t0 + e / q_.cv; }
  // The melt temperature at density rho.
  double meltTemperature(double rho) const;

 private:
  // G / G0: the pressure and temperature bracket, 0 from the melt on.
  double softening(const StrengthState& s) const;
  Parameters q_;
};

}  // namespace pecm
