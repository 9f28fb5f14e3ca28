#pragma once
// A pair as the variable-h members see it, with each particle's own smoothing length
// (sph-gradh, gsph): the pair interacts inside the larger of the two supports, and each side's
// kernel derivative F_i = dW(r, h_i)/dr, F_j = dW(r, h_j)/dr is 0 outside its own support.
#include <algorithm>
#include <cmath>

#include "framework/base/Types.hpp"
#include "framework/kernels/Kernels.hpp"

namespace pecm {

template <int D>
struct TwoKernelPair {
  double r = 0.0;
  double Fi = 0.0;
  double Fj = 0.0;
  Vec<D> rhat;  // x_ij / r
};

// Fills p for the separation x_ij = x_i - x_j, with the smoothing lengths and their inverses;
// false outside both supports (or at r = 0).
template <class K, int D>
inline bool twoKernelPair(const Vec<D>& xij, double hi, double hj, double hinvI, double hinvJ,
                          TwoKernelPair<D>& p) {
  constexpr double support = K::kSupport;
  const double r2 = xij.squaredNorm();
  const double reach = support * std::max(hi, hj);
  if (r2 >= reach * reach || r2 == 0.0) return false;
  p.r = std::sqrt(r2);
  p.Fi = p.r < support * hi ? kernelDerivativeOfInverse<K, D>(p.r, hinvI) : 0.0;
  p.Fj = p.r < support * hj ? kernelDerivativeOfInverse<K, D>(p.r, hinvJ) : 0.0;
  if constexpr (D == 1) {
    p.rhat[0] = xij[0] < 0.0 ? -1.0 : 1.0;  // sqrt(x^2) = |x| exactly
  } else {
    p.rhat = xij / p.r;
  }
  return true;
}

template <class K, int D>
inline bool twoKernelPair(const Vec<D>& xij, double hi, double hj, TwoKernelPair<D>& p) {
  return twoKernelPair<K, D>(xij, hi, hj, 1.0 / hi, 1.0 / hj, p);
}

}  // namespace pecm
