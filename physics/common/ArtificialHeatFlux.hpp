#pragma once
// Artificial heat flux (Liu & Liu 2003 after Fulk 1994, a Noh-type conduction term):
//   zeta_i = g1 h_i c_i + g2 h_i^2 (|div v_i| - div v_i),   zeta_ij = (zeta_i + zeta_j) / 2.
// SPH, the paper's eq. (3) (heatFluxTerm):
//   (de_i/dt)_heat = sum_j m_j 2 zeta_ij / (rho_ij (r_ij^2 + eta h_ij^2)) (x_ij . grad_i W_ij)
//                    (e_i - e_j).
// As x_ij . grad_i W_ij = r dW/dr < 0, heat flows from the hotter particle to the colder one.
// In the paper's eq. (3), 1/2 m_j H_ij x_ij . grad W is this term, so
//   H_ij^(SPH) = 4 zeta_ij (e_i - e_j) / (rho_ij (r_ij^2 + eta h_ij^2)).
// The pair term is antisymmetric in (i, j), so it conserves total energy exactly.
// PECM, the paper's section 3 (pecmHeatFlux): the vector
//   H_ij^(PECM) = 2 zeta_ij rho_ij (e_i - e_j) x_ij / (r_ij^2 + eta h_ij^2),
// dotted with a gradient g, in de_i/dt = (1/rho_i) sum_j b_j H_ij . g_ij; with the kernel
// gradient (heat_gradient = "kernel") V_i V_j H_ij . grad_i W_ij is antisymmetric too.
#include <cmath>

namespace pecm {

inline double heatDiffusivity(double h, double c, double divv, double g1, double g2) {
  return g1 * h * c + g2 * h * h * (std::abs(divv) - divv);
}

// The SPH pair's contribution to de_i/dt divided by m_j.
inline double heatFluxTerm(double zetaij, double rhoij, double r2, double hij, double eta,
                           double xdotgradW, double ei, double ej) {
  return 2.0 * zetaij / (rhoij * (r2 + eta * hij * hij)) * xdotgradW * (ei - ej);
}

// H_ij^(PECM) . g for x_ij . g = xdotg.
inline double pecmHeatFlux(double zetaij, double rhoij, double r2, double hij, double eta,
                           double xdotg, double ei, double ej) {
  return 2.0 * zetaij * rhoij * (ei - ej) / (r2 + eta * hij * hij) * xdotg;
}

}  // namespace pecm
