#pragma once
// The pair interactions of the grad-h SPH member (sph-gradh; GradhHydro.hpp), the fully
// conservative variable-h SPH of Springel & Hernquist (2002, MNRAS 333, 649, section 2) and
// Price (2012, J. Comput. Phys. 231, 759, section 3), in the form of SWIFT's "Minimal" scheme.
// Each particle's kernel has its own smoothing length: with r_hat = x_ij / r_ij,
//   F_i = dW(r_ij, h_i)/dr,  F_j = dW(r_ij, h_j)/dr   (negative inside the support, else 0),
//   A_i = P_i / (Omega_i rho_i^2),  w = v_ij . r_hat,  Fbar = (F_i + F_j) / 2;
//   pressure   dv_i/dt -= m_j (A_i F_i + A_j F_j) r_hat                       (gradhPressure)
//              du_i/dt += m_j A_i F_i w                                       (gradhOwnWork)
//   viscosity  for w < 0 (Monaghan 1997): v_sig = c_i + c_j - beta w,
//              Pi_ij = -alpha_ij v_sig w / (rho_i + rho_j), alpha_ij = (alpha_i + alpha_j)/2
//              dv_i/dt -= m_j Pi_ij Fbar r_hat,  du_i/dt += m_j Pi_ij Fbar w / 2  (signalViscosity)
//   conduction (Price 2008, J. Comput. Phys. 227, 10040, eq. 28), rho_bar = (rho_i + rho_j)/2:
//              v_u = sqrt(|P_i - P_j| / rho_bar),
//              du_i/dt += m_j alpha_u v_u (u_i - u_j) Fbar / rho_bar          (priceConductivity)
// (Fbar < 0: heat flows from the hotter particle.) Every term is antisymmetric under i <-> j
// with the pair's masses: m_i dv_i + m_j dv_j = 0 and m_i (du_i + v_i . dv_i) + m_j (...) = 0
// exactly for any h_i, h_j (tests/test_pair_physics.cpp), so that momentum and total energy are
// conserved by the semi-discrete equations with variable h.
#include <algorithm>
#include <cmath>

#include "framework/base/Types.hpp"

namespace pecm {

// One particle of a pair as the grad-h pair sums see it.
struct GradhSide {
  double m = 0.0;
  double rho = 0.0;
  double A = 0.0;      // P / (Omega rho^2)
  double p = 0.0;      // P
  double c = 0.0;      // sound speed
  double u = 0.0;      // specific internal energy
  double alpha = 0.0;  // viscosity coefficient (alpha times the Balsara factor)
};

// The options of the pair sums ([sph-gradh]).
struct GradhPairOptions {
  double beta = 3.0;    // signal-velocity coefficient of the viscosity
  double alphaU = 0.0;  // conductivity coefficient (0: off)
};

// The contribution of neighbour j to owner i's rates.
template <int D>
struct GradhPairRates {
  Vec<D> dv = Vec<D>::Zero();
  double de = 0.0;
  double signal = 0.0;  // v_sig of the pair (c_i + c_j - beta min(w, 0))
};

// The scalar S of the pressure force dv_i/dt -= m_j S r_hat.
inline double gradhPressure(const GradhSide& i, const GradhSide& j, double Fi, double Fj) {
  return i.A * Fi + j.A * Fj;
}

// du_i/dt per unit m_j of i's own pressure work.
inline double gradhOwnWork(const GradhSide& i, double Fi, double w) {
  return i.A * Fi * w;
}

struct SignalViscosity {
  double pi = 0.0;      // Pi_ij (0 for receding pairs)
  double signal = 0.0;  // v_sig
};

// Monaghan's (1997) signal-velocity viscosity of a pair approaching at w = v_ij . r_hat.
inline SignalViscosity signalViscosity(const GradhSide& i, const GradhSide& j, double w,
                                       double beta) {
  const double approach = std::min(w, 0.0);
  SignalViscosity q;
  q.signal = i.c + j.c - beta * approach;
  q.pi = -0.5 * (i.alpha + j.alpha) * q.signal * approach / (i.rho + j.rho);
  return q;
}

// du_i/dt per unit m_j of Price's (2008) artificial conductivity (alphaU = 0: none).
inline double priceConductivity(const GradhSide& i, const GradhSide& j, double Fbar,
                                double alphaU) {
  const double rhoBar = 0.5 * (i.rho + j.rho);
  const double vu = std::sqrt(std::abs(i.p - j.p) / rhoBar);
  return alphaU * vu * (i.u - j.u) * Fbar / rhoBar;
}

// Neighbour j's contribution to owner i's rates, vij = v_i - v_j, rhat = x_ij / r_ij.
template <int D>
inline GradhPairRates<D> gradhPair(const GradhPairOptions& o, const GradhSide& i,
                                   const GradhSide& j, const Vec<D>& rhat, const Vec<D>& vij,
                                   double Fi, double Fj) {
  const double w = vij.dot(rhat);
  const double Fbar = 0.5 * (Fi + Fj);
  const SignalViscosity q = signalViscosity(i, j, w, o.beta);
  GradhPairRates<D> r;
  r.dv = -(j.m * (gradhPressure(i, j, Fi, Fj) + q.pi * Fbar)) * rhat;
  r.de = j.m * (gradhOwnWork(i, Fi, w) + 0.5 * q.pi * Fbar * w);
  if (o.alphaU > 0.0) r.de += j.m * priceConductivity(i, j, Fbar, o.alphaU);
  r.signal = q.signal;
  return r;
}

}  // namespace pecm
