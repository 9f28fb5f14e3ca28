#pragma once
// The isentrope through a state (rho_K, e_K) of a general EOS, integrated towards lower density
// in t = ln rho (smooth down to vacuum for gamma-law gases):
//   de/dt = p(rho, e) / rho                  (de = p / rho^2 drho, constant entropy)
//   dw/dt = -c(rho, e)                       (w = integral from rho to rho_K of c / rho' drho')
// with the consistent sound speed c^2 = dp/drho|_e + p / rho^2 dp/de|_rho. Across a rarefaction
// the velocity is u = u_K + w on the left and u_K - w on the right. Integration is classical
// RK4 with step doubling (local error below 1e-12 of the scales), and stops at the first zero
// of a monotone event function, located by Brent's method within the last step, or at the end
// of the isentrope: c^2 <= 0 (the spinodal, for EOS that go into tension), c below 1e-11 of
// c_K (vacuum of a gamma-law gas), rho below 1e-8 rho_K in tension (p <= 0), or rho below
// 1e-304 rho_K. For a gamma-law gas (Eos::gammaLawIndex) the isentrope is taken in closed form,
//   p = p_K r^gamma, e = e_K r^(gamma - 1), c = c_K r^((gamma - 1)/2), w = 2 (c_K - c)/(gamma - 1)
// with r = rho / rho_K, the event located by Brent's method in ln rho and the same ends; the
// integration would need ~1e4 steps per expansion at gamma = 370 (a scene's typo for 3.70 made
// `pecm check` take 11 s).
#include <functional>

#include "framework/core/Eos.hpp"

namespace pecm {

struct IsentropePoint {
  double rho = 0.0;
  double e = 0.0;
  double w = 0.0;  // integral of c / rho from rho to rho_K
  double p = 0.0;
  double c = 0.0;
};

class Isentrope {
 public:
  Isentrope(const Eos& eos, double rho, double e);

  const IsentropePoint& start() const { return start_; }
  IsentropePoint at(double lnRho, double e, double w) const;

  // Expands from the start until `event` (monotone, negative at the start) reaches zero;
  // returns that point, or the end of the isentrope with `ended` set.
  struct Result {
    IsentropePoint point;
    bool ended = false;
  };
  Result expandUntil(const std::function<double(const IsentropePoint&)>& event) const;
  // Expands to pressure p (>= the end of the isentrope, or `ended`).
  Result expandToPressure(double p) const;

 private:
  void derivatives(double t, const double y[2], double dydt[2]) const;
  void rk4(double t, const double y[2], double dt, double out[2]) const;
  IsentropePoint gammaLawAt(double lnRho) const;
  Result expandGammaLaw(const std::function<double(const IsentropePoint&)>& event) const;

  const Eos& eos_;
  IsentropePoint start_;
  double scaleE_, scaleW_;
  double gamma_;  // > 1 for a gamma-law gas, else 0
};

}  // namespace pecm
