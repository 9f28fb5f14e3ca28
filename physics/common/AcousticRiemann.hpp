#pragma once
// The pair state of the contact SPH of Parshikov & Medin (2002, J. Comput. Phys. 180, 358):
// the acoustic (linearised) Riemann problem between particles i and j along the pair axis
// s = (x_j - x_i)/r, with i on the left, j on the right and impedances Z = rho c:
//   U* = (Z_i u_i + Z_j u_j - (p_j - p_i)) / (Z_i + Z_j),          u = v . s
//   P* = (Z_j p_i + Z_i p_j + Z_i Z_j (u_i - u_j)) / (Z_i + Z_j),
//   v*_ij = (v_i + v_j)/2 + (U* - (u_i + u_j)/2) s   (the tangential part is the mean).
// At a contact of very different impedances the light side sees P* ~ p_light + (Z_l/Z_h) p_heavy,
// not the heavy side's pressure, and the heavy side's boundary moves at U* ~ u_h - p_h / Z_h:
// the acoustic estimate of the exact contact state. P* - mean(p) = Z_i Z_j (u_i - u_j)/(Z_i + Z_j)
// is the scheme's dissipation (a linear viscosity that needs no coefficient). Where the pair
// separates faster than the acoustic estimate can hold (P* below zero while neither particle is
// in tension), P* is set to 0: the exact Riemann solution there is a cavity.
#include <algorithm>

#include "framework/base/Types.hpp"

namespace pecm {

template <int D>
struct RiemannPairState {
  double p = 0.0;  // P*
  Vec<D> v;        // v*_ij
};

// xij = x_i - x_j, r = |x_ij| > 0.
template <int D>
inline RiemannPairState<D> acousticPairState(const Vec<D>& xij, double r, const Vec<D>& vi,
                                             const Vec<D>& vj, double pi, double pj, double Zi,
                                             double Zj) {
  const Vec<D> s = -xij / r;
  const double ui = vi.dot(s), uj = vj.dot(s);
  const double Zsum = Zi + Zj;
  RiemannPairState<D> state;
  double ustar = 0.5 * (ui + uj);
  if (Zsum > 0.0) {
    ustar = (Zi * ui + Zj * uj - (pj - pi)) / Zsum;
    state.p = (Zj * pi + Zi * pj + Zi * Zj * std::max(ui - uj, 0.0)) / Zsum;
  } else {
    state.p = 0.5 * (pi + pj);
  }
  const double floor = std::min({pi, pj, 0.0});
  state.p = std::max(state.p, floor);
  state.v = 0.5 * (vi + vj) + (ustar - 0.5 * (ui + uj)) * s;
  return state;
}

}  // namespace pecm
