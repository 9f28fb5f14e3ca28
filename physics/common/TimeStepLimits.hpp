#pragma once
// Time-step limits shared by the hydro modules, at Courant number 1 (the integrator multiplies
// by its cfl, tau of the paper):
//   signal:  h_i / (c_i + 1.2 (alpha c_i + beta max_j |mu_ij|))    (Monaghan 1989)
//   force:   sqrt(h_i / |a_i|)
//   change:  0.5 rho_i / |drho_i/dt|: no step changes a density by more than cfl / 2 of its
//            value (a quarter at the paper's tau = 0.5).
//            A CFL-only step lets a pair separating at 18 km/s (example 3) expand a particle,
//            and drive its e below zero, within one step. (An e_i / |de_i/dt| limit is not
//            used: a Mie-Grueneisen metal at e ~ 0, ex4, legitimately changes e by far more than
//            e itself.)
#include <algorithm>
#include <cmath>

#include "framework/base/Types.hpp"

namespace pecm {

// The signal speed of the first limit, with a member's viscosity coefficients (alpha, beta)
// and the largest |mu_ij| of the owner's pairs.
inline double monaghanSignalSpeed(double c, double alpha, double beta, double muMax) {
  return c + 1.2 * (alpha * c + beta * muMax);
}

inline double changeLimitedStep(double rho, double drho) {
  return drho != 0.0 && rho > 0.0 ? 0.5 * rho / std::abs(drho) : kInfinity;
}

}  // namespace pecm
