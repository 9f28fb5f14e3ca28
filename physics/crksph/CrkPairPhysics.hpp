#pragma once
// CRKSPH's pair interaction (Frontiere, Raskin & Owen 2017; CrkHydro.hpp), with
// gi = grad_i W^R_ij and gj = grad_j W^R_ji the linear reproducing kernel's gradients:
//   crkSideViscosity   Q_i = rho_i (-C_l c_i mu_i + C_q mu_i^2),
//                      mu_i = min(0, v_ij . x_ij / h_i / (r_ij^2 / h_i^2 + eps^2))   (PySPH)
//   crkPairForce       F_ij = -1/2 V_i V_j (p_i + p_j + Q_i + Q_j) (gi - gj)        (eq. 64)
//   crkRiemannForce    F_ij = -V_i V_j P*_ij (gi - gj)      (the acoustic pair state)
//   crkWorkShare       f_ij, the fraction of the pair's work -F_ij . v_ij that i receives
// F_ji = -F_ij (swap i and j: gi <-> gj), and f_ij + f_ji = 1, so the pair conserves momentum and
// total energy exactly (tests/test_pair_physics.cpp).
//   crkReconstructedApproach: v_ij . x_ij with the velocities reconstructed to the pair's
//   midpoint by the limited linear reconstruction (section 2.3; CrkHydro.hpp).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "framework/base/Types.hpp"
#include "physics/common/ArtificialViscosity.hpp"

namespace pecm {

struct CrkViscosityTerm {
  double q = 0.0;   // Q_i (Pa)
  double mu = 0.0;  // mu_i (m/s)
};

// vx = v_ij . x_ij (possibly reconstructed), eps2 = eps^2.
inline CrkViscosityTerm crkSideViscosity(double vx, double r2, double h, double c, double rho,
                                         double cl, double cq, double eps2) {
  const double mu = std::min(0.0, vx / h / (r2 / (h * h) + eps2));
  return {rho * viscosityBracket(mu, c, cl, cq), mu};
}

template <int D>
inline Vec<D> crkPairForce(double Vi, double Vj, double pi, double pj, double Qi, double Qj,
                           const Vec<D>& gi, const Vec<D>& gj) {
  return (-0.5 * Vi * Vj * (pi + pj + Qi + Qj)) * (gi - gj);
}

template <int D>
inline Vec<D> crkRiemannForce(double Vi, double Vj, double pstar, const Vec<D>& gi,
                              const Vec<D>& gj) {
  return (-Vi * Vj * pstar) * (gi - gj);
}

// The energy-weighted split: with b_i = m_i / (m_i + m_j) and
// chi = sgn(work) (e_j - e_i) / (|e_j - e_i| + w s), s = |e_i| + |e_j| (or min(|e_i|, |e_j|)
// when ofSmaller), f_ij = b_i + chi (1 - b_i) for chi > 0, b_i (1 + chi) otherwise.
inline double crkWorkShare(double massI, double massJ, double ei, double ej, double pairWork,
                           double width, bool ofSmaller) {
  const double bi = massI / (massI + massJ);
  const double eji = ej - ei;
  // w (|e_i| + |e_j|), or w min(|e_i|, |e_j|): then the colder particle's share of a cooling
  // pair's work, b_i (1 + chi), falls with its own energy and cannot take it below zero.
  const double scale =
      ofSmaller ? std::min(std::abs(ei), std::abs(ej)) : std::abs(ei) + std::abs(ej);
  const double w = width * scale + 1e-300;
  const double sign = pairWork > 0.0 ? 1.0 : (pairWork < 0.0 ? -1.0 : 0.0);
  const double chi = sign * eji / (std::abs(eji) + w);
  return chi > 0.0 ? bi + chi * (1.0 - bi) : bi * (1.0 + chi);
}

// gradVi, gradVj: the velocity gradients dv_a/dx_b of i and j; etaCrit, etaFold: the
// limiter's fold at small separations.
template <int D>
inline double crkReconstructedApproach(const Vec<D>& vij, const Vec<D>& xij,
                                       const Eigen::Matrix<double, D, D>& gradVi,
                                       const Eigen::Matrix<double, D, D>& gradVj, double r,
                                       double hi, double hj, double etaCrit, double etaFold) {
  const Vec<D> half = 0.5 * xij;
  const Vec<D> di = gradVi * half, dj = gradVj * half;
  const double gi2 = half.dot(di), gj2 = half.dot(dj);
  double phi = 0.0;
  if (gi2 * gj2 > 0.0) {
    const double ai = std::abs(gi2), aj = std::abs(gj2);
    const double ratio = std::min(ai, aj) / std::max(ai, aj);  // min(g_i / g_j, g_j / g_i)
    phi = 4.0 * ratio / ((1.0 + ratio) * (1.0 + ratio));
    const double eta = r / std::max(hi, hj);
    if (eta < etaCrit) {
      const double fold = (eta - etaCrit) / etaFold;
      phi *= std::exp(-fold * fold);
    }
  }
  return (vij - phi * (di + dj)).dot(xij);
}

}  // namespace pecm
