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

// Fills p for the separation x_ij = x_i - x_j; false outside both supports (or at r = 0).
template <class K, int D>
inline bool twoKernelPair(const Vec<D>& xij, double hi, double hj, TwoKernelPair<D>& p) {
  constexpr double support = K::kSupport;
  const double r2 = xij.squaredNorm();
  const double reach = support * std::max(hi, hj);
  if (r2 >= reach * reach || r2 == 0.0) return false;
  p.r = std::sqrt(r2);
  p.Fi = p.r < support * hi ? kernelDerivative<K, D>(p.r, hi) : 0.0;
  p.Fj = p.r < support * hj ? kernelDerivative<K, D>(p.r, hj) : 0.0;
  p.rhat = xij / p.r;
  return true;
}

}  // namespace pecm
