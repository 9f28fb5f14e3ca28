#pragma once
// Johnson-Cook strength (Johnson & Cook 1983, 7th Int. Symp. Ballistics, The Hague), a constant
// shear modulus G and the flow stress
//   Y = (A + B eps_p^n) (1 + C ln(max(eps_dot / eps_dot0, 1))) (1 - T*^m),
//   T* = (T - T_room) / (T_melt - T_room),  T = T_room + e / c_v,
// with T* <= 0 taken as 0 (no hardening below room temperature) and Y = 0 from T* >= 1 (melt).
// Rates below eps_dot0 take the quasi-static factor 1 (the logarithm would soften).
//
// Usage (OFHC copper of Johnson & Cook 1983):
//   strength = { model = "johnson-cook", G = 4.6e10, A = 9.0e7, B = 2.92e8, n = 0.31,
//                C = 0.025, m = 1.09, t_melt = 1356.0, cv = 383.0,
//                t_room = 298.0, eps_dot0 = 1.0 }   # optional: these defaults
#include <memory>

#include "framework/core/BuildContext.hpp"
#include "framework/core/StrengthModel.hpp"

namespace pecm {

class JohnsonCookStrength final : public StrengthModel {
 public:
  struct Parameters {
    double G, A, B, n, C, m, tMelt, cv;
    double tRoom = 298.0, epsDot0 = 1.0;
  };
  explicit JohnsonCookStrength(const Parameters& p) : q_(p) {}
  static std::unique_ptr<StrengthModel> fromScene(const SceneNode& node, const BuildContext&);

  std::string typeName() const override { return "johnson-cook"; }
  std::string describe() const override;
  double shearModulus(const StrengthState&) const override { return q_.G; }
  double yieldStress(const StrengthState& s) const override;
  double temperature(double e) const override { return q_.tRoom + e / q_.cv; }

 private:
  Parameters q_;
};

}  // namespace pecm
