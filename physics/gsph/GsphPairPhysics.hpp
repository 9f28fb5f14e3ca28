#pragma once
// The pair interactions of Godunov SPH (gsph; GsphHydro.hpp): each pair exchanges momentum and
// energy through the star state of a one-dimensional Riemann problem along the pair's axis
// (Inutsuka 2002, J. Comput. Phys. 179, 238; Cha & Whitworth 2003, MNRAS 340, 73), between
// the two particles' states reconstructed to the pair's midpoint (second order, slope-limited)
// or taken as they are (first order). With s = (x_j - x_i)/r the axis from i to j (i on the
// left), u = v . s, B_i = V_i^2 / Omega_i and F_i = dW(r_ij, h_i)/dr:
//   m_i dv_i/dt = - sum_j P*_ij (B_i F_i + B_j F_j) r_hat,                r_hat = x_ij / r = -s
//   m_i du_i/dt =   sum_j P*_ij (B_i F_i + B_j F_j) (U*_ij - u_i),
// the force of the number-density (volume) Lagrangian of Hopkins (2013, eq. 17) and Saitoh &
// Makino (2013) with both pressures replaced by the pair's P*, and the work of that force at
// the contact's velocity U* (Cha & Whitworth 2003, eq. 40). P* and U* are symmetric under
// i <-> j (the mirrored problem), (B_i F_i + B_j F_j) r_hat antisymmetric: the pair's momentum
// and total energy exchange cancel exactly for any h_i, h_j, masses and EOS
// (tests/test_gsph.cpp). With equal masses B_i = m^2 / (Omega_i rho_i^2): grad-h SPH's force
// with P_i, P_j -> P*.
// Riemann solvers: HLLC (Toro, Spruce & Speares 1994) with Davis's wave speeds
//   S_L = min(u_L - c_L, u_R - c_R),  S_R = max(u_L + c_L, u_R + c_R),
//   S* = (p_R - p_L + rho_L u_L (S_L - u_L) - rho_R u_R (S_R - u_R))
//        / (rho_L (S_L - u_L) - rho_R (S_R - u_R)),
//   U* = S*,  P* = p_L + rho_L (S_L - u_L)(S* - u_L),
// which needs each side's rho, u, p and c only, so any two EOS meet at a contact; or the
// acoustic (linearised) solver of AcousticRiemann.hpp. Either way P* is floored at
// min(p_L, p_R, 0) (two sides that separate faster than they can hold: a cavity).
#include <algorithm>
#include <cmath>

#include "framework/base/Types.hpp"
#include "physics/common/AcousticRiemann.hpp"

namespace pecm {

enum class GsphSolver { Hllc, Acoustic };
enum class GsphLimiter { None, Minmod, VanLeer };

// One side of the pair's Riemann problem along its axis.
struct RiemannInput {
  double rho = 0.0;
  double u = 0.0;  // velocity along the axis from the left particle to the right one
  double p = 0.0;
  double c = 0.0;
};

struct RiemannStar {
  double p = 0.0;  // P*
  double u = 0.0;  // U*, along the axis
};

inline RiemannStar hllcStar(const RiemannInput& L, const RiemannInput& R) {
  const double sL = std::min(L.u - L.c, R.u - R.c);
  const double sR = std::max(L.u + L.c, R.u + R.c);
  const double qL = L.rho * (sL - L.u);  // <= 0: the mass flux through the left wave
  const double qR = R.rho * (sR - R.u);  // >= 0
  RiemannStar star;
  const double q = qL - qR;
  if (q < 0.0) {
    star.u = (R.p - L.p + qL * L.u - qR * R.u) / q;
    star.p = L.p + qL * (star.u - L.u);
  } else {  // two cold particles at rest relative to each other: nothing to resolve
    star.u = 0.5 * (L.u + R.u);
    star.p = 0.5 * (L.p + R.p);
  }
  star.p = std::max(star.p, std::min({L.p, R.p, 0.0}));
  return star;
}

inline RiemannStar acousticStar(const RiemannInput& L, const RiemannInput& R) {
  // AcousticRiemann.hpp in one dimension, i on the left (x_ij = -1, r = 1).
  const RiemannPairState<1> s = acousticPairState<1>(Vec<1>(-1.0), 1.0, Vec<1>(L.u), Vec<1>(R.u),
                                                     L.p, R.p, L.rho * L.c, R.rho * R.c);
  return {s.p, s.v[0]};
}

inline RiemannStar riemannStar(GsphSolver solver, const RiemannInput& L, const RiemannInput& R) {
  return solver == GsphSolver::Hllc ? hllcStar(L, R) : acousticStar(L, R);
}

inline RiemannInput mirrored(const RiemannInput& q) {
  return {q.rho, -q.u, q.p, q.c};
}

// The pair's star state (U* along the axis from L to R) solved in one orientation of the pair
// whichever particle owns the sum: as given when `given` is true, else as the mirrored problem
// (R on the left, velocities negated). The two owners of a pair pass opposite `given` and so
// compute P* and U* from the same operations: bitwise the same P*, U* exactly negated, and the
// pair's momentum and energy exchange cancel to the last bit of the pair force's products.
inline RiemannStar orientedStar(GsphSolver solver, const RiemannInput& L, const RiemannInput& R,
                                bool given) {
  if (given) return riemannStar(solver, L, R);
  RiemannStar s = riemannStar(solver, mirrored(R), mirrored(L));
  s.u = -s.u;
  return s;
}

// Whether an axis is the pair's orientation for orientedStar: its first non-zero component is
// positive (the axis from i to j for one owner, its negative for the other).
template <int D>
inline bool positiveOrientation(const Vec<D>& axis) {
  for (int d = 0; d < D; ++d) {
    if (axis[d] != 0.0) return axis[d] > 0.0;
  }
  return true;
}

// The limited increment from a particle's value to the midpoint's: `slope` from its gradient
// (grad q . (x_j - x_i)/2), `pair` from the pair's difference ((q_j - q_i)/2). Both limiters
// keep the reconstructed value between q_i and q_j (and so a positive density or pressure
// positive): minmod takes the smaller increment of the same sign, van Leer their harmonic
// mean 2 a b / (a + b); opposite signs (an extremum) give 0.
inline double limitedIncrement(GsphLimiter limiter, double slope, double pair) {
  if (limiter == GsphLimiter::None || slope * pair <= 0.0) return 0.0;
  if (limiter == GsphLimiter::Minmod) return std::abs(slope) < std::abs(pair) ? slope : pair;
  return 2.0 * slope * pair / (slope + pair);
}

// The pair's geometric factor G = B_i F_i + B_j F_j (F < 0 inside the supports).
inline double gsphGeometry(double Bi, double Fi, double Bj, double Fj) {
  return Bi * Fi + Bj * Fj;
}

// Owner i's rates from neighbour j, given the star state along s = -r_hat:
// m_i dv_i/dt += -P* G r_hat and m_i du_i/dt += P* G (U* - u_i) (the work of the pair force
// on i at i's velocity relative to the contact's; G < 0: a particle the contact slows heats);
// divided by m_i here.
template <int D>
struct GsphPairRates {
  Vec<D> dv = Vec<D>::Zero();
  double de = 0.0;
};

template <int D>
inline GsphPairRates<D> gsphPair(const RiemannStar& star, double G, double mi, double ui,
                                 const Vec<D>& rhat) {
  GsphPairRates<D> r;
  const double f = star.p * G / mi;
  r.dv = -f * rhat;
  r.de = f * (star.u - ui);
  return r;
}

}  // namespace pecm
