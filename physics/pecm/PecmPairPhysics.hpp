#pragma once
// PECM's pair interaction (Ma & Zhao 2017, section 3; PecmHydro.hpp): what neighbour j adds to
// the sums of owner i. The pair's velocity and pressure are
//   mean pair (pecmMeanPair):        u_ij = v_ij + Phi_ij,        q_ij = p_j - k p_i + Pi_ij
//   Riemann pair (pecmRiemannPair):  u_ij = 2 (v_i - v*_ij),      q_ij = 2 P*_ij - p_i - k p_i
// (k = 1 for pressure = "difference", 0 as printed; the acoustic state (P*, v*) of
// physics/common/AcousticRiemann.hpp replaces Pi and Phi), and the sums
//   drho_i/dt = rho_i sum_j b_j u_ij . gR
//   dv_i/dt   = - sum_j b_j q_ij gP
//   de_i/dt   = (1/rho_i) sum_j b_j [ p_i u_ij . gR + (Pi_ij / 2) u_ij . gQ + H_ij . gH ]
// with gR = grad_i W^RKPM_ij, gP = grad_i W^PECM_ij, and gQ, gH the viscous work's and the heat
// flux's gradients (grad W^RKPM as printed, or the kernel's grad W: viscous_work,
// heat_gradient). The modularizing factors:
//   Pi_ij  = (-alpha c_ij mu_ij + beta mu_ij^2) rho_ij     (ArtificialViscosity.hpp)
//   Phi_ij = delta h_ij x_ij (p_i - p_j) / ((r_ij^2 + theta h_ij^2) c_ij rho_ij)
//   H_ij   = 2 zeta_ij rho_ij (e_i - e_j) x_ij / (r_ij^2 + eta h_ij^2)   (ArtificialHeatFlux.hpp)
// Phi_ij is symmetric in (i, j) (x_ij and p_i - p_j both change sign), so u_ij + u_ji = 2 Phi_ij:
// the velocity adjustment is a pair expansion rate, not an exchange.
#include "framework/base/Types.hpp"
#include "framework/core/ModularizingFactors.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/ArtificialViscosity.hpp"

namespace pecm {

template <int D>
struct PecmPairState {
  Vec<D> u;                  // u_ij
  double pressure = 0.0;     // q_ij
  double viscousWork = 0.0;  // Pi_ij / 2
  double mu = 0.0;           // mu_ij (for the signal-speed step)
};

// Phi_ij; zero where c_ij = 0: p_i - p_j = O(c^2) as c -> 0 (a gamma-law gas has
// p = rho c^2 / gamma), so Phi = O(c), and a cold gas (Noh's, c = 0) takes 0 rather than 0/0.
template <int D>
inline Vec<D> velocityAdjustment(const Vec<D>& xij, double r2, double hij, double pi, double pj,
                                 double cij, double rhoij, double delta, double theta) {
  if (!(cij > 0.0)) return Vec<D>::Zero();
  return (delta * hij * (pi - pj) / ((r2 + theta * hij * hij) * cij * rhoij)) * xij;
}

// shift: k p_i; adjust: whether Phi_ij is added (some matter has delta != 0, and the pair
// passes the velocity adjustment's switch); approach: the v_ij . x_ij that Pi_ij sees (v_ij's,
// or the velocities reconstructed to the midpoint: viscosity = "limited").
template <int D>
inline PecmPairState<D> pecmMeanPair(const Vec<D>& vij, const Vec<D>& xij, double r2, double hij,
                                     double pi, double pj, double cij, double rhoij,
                                     const ModularizingFactors& f, double shift, bool adjust,
                                     double approach) {
  PecmPairState<D> state;
  state.u = vij;
  state.pressure = pj - shift;
  const ViscosityTerm q =
      pecmViscousPressure(approach, r2, hij, cij, rhoij, f.alpha, f.beta, f.eps);
  state.pressure += q.pi;  // Pi_ij = 0 for a receding pair
  state.viscousWork = 0.5 * q.pi;
  state.mu = q.mu;
  if (adjust) state.u += velocityAdjustment<D>(xij, r2, hij, pi, pj, cij, rhoij, f.delta, f.theta);
  return state;
}

template <int D>
inline PecmPairState<D> pecmRiemannPair(const Vec<D>& vi, double pi,
                                        const RiemannPairState<D>& star, double shift) {
  PecmPairState<D> state;
  state.u = 2.0 * (vi - star.v);
  state.pressure = 2.0 * star.p - pi - shift;
  return state;
}

}  // namespace pecm
