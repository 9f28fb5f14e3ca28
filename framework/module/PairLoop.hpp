#pragma once
// The pair loop that every particle method shares: the neighbours j of owner i inside the
// kernel support of the pair, W(r_ij, h_ij) with h_ij = (h_i + h_j)/2, and their geometry.
// The body is a lambda, inlined into the module's sweep (no call per pair at run time).
#include <cmath>

#include "framework/module/StageContext.hpp"

namespace pecm {

template <int D>
struct PairGeometry {
  Index j;
  Vec<D> xij;  // x_i - x_j
  double r2;
  double r;
  double hij;
};

// Calls body(pair) for each neighbour j != i of owner i with 0 < r_ij < support h_ij.
template <class K, int D, class Body>
[[gnu::flatten]] inline void forEachPair(const StageContext<D>& s, std::size_t i, const Vec<D>& xi,
                                         double hi, Body&& body) {
  constexpr double support2 = K::kSupport * K::kSupport;
  for (Index j : s.neighbors->neighbors(i)) {
    PairGeometry<D> pair;
    pair.j = j;
    pair.xij = xi - s.position(j);
    pair.r2 = pair.xij.squaredNorm();
    pair.hij = 0.5 * (hi + s.h[j]);
    if (pair.r2 >= support2 * pair.hij * pair.hij || pair.r2 == 0.0) continue;
    pair.r = std::sqrt(pair.r2);
    body(pair);
  }
}

// grad_i W(r_ij, h_ij) of a pair.
template <class K, int D>
inline Vec<D> kernelGradient(const PairGeometry<D>& pair) {
  return (kernelDerivative<K, D>(pair.r, pair.hij) / pair.r) * pair.xij;
}

}  // namespace pecm
