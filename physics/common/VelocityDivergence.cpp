#include "physics/common/VelocityDivergence.hpp"

namespace pecm {

namespace {

template <class K, int D>
void divergence(StageContext<D>& s) {
  double* divv = s.field(Field::VelocityDivergence);
  for (std::size_t i = 0; i < s.n; ++i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const Vec<D> vi = s.velocity(static_cast<Index>(i));
    const double hi = s.h[i];
    double sum = 0.0;
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<D> xij = xi - s.position(j);
      const double r2 = xij.squaredNorm();
      const double hij = 0.5 * (hi + s.h[j]);
      if (r2 >= K::kSupport * K::kSupport * hij * hij || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      const double dW = kernelDerivative<K, D>(r, hij) / r;
      sum += s.m[j] / s.density(j) * dW * (s.velocity(j) - vi).dot(xij);
    }
    divv[i] = sum;
  }
  s.ghosts->copyToGhosts(divv, s.n);
}

}  // namespace

template <int D>
void VelocityDivergence<D>::evaluate(StageContext<D>& s) {
  std::visit([&](auto k) { divergence<decltype(k), D>(s); }, s.kernel);
}

template class VelocityDivergence<1>;
template class VelocityDivergence<2>;
template class VelocityDivergence<3>;

}  // namespace pecm
