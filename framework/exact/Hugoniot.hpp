#pragma once
// The shocked state of a general EOS: for a pre-shock state K = (rho_K, e_K, p_K) and a
// post-shock pressure p > p_K, the Hugoniot energy equation
//   e - e_K = (p + p_K) / 2 (1/rho_K - 1/rho)
// with p = p(rho, e) is solved for the specific volume tau = 1/rho in (0, tau_K): the branch
// nearest tau_K (the weakest compression), bracketed by scanning down from tau_K and refined by
// TOMS 748. The mass flux is j = sqrt((p - p_K) / (tau_K - tau)) and the velocity jump
// |u - u_K| = sqrt((p - p_K)(tau_K - tau)) (Rankine-Hugoniot mass and momentum).
#include "framework/core/Eos.hpp"

namespace pecm {

struct ShockState {
  double rho = 0.0;
  double e = 0.0;
  double massFlux = 0.0;  // j = rho_K |u_K - S| = rho |u - S|
  double jump = 0.0;      // |u - u_K|
};

// Throws std::domain_error if no compressed state reaches p.
ShockState shockState(const Eos& eos, double rhoK, double eK, double pK, double p);

}  // namespace pecm
