#include "physics/common/VelocityDivergence.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/module/PairLoop.hpp"

namespace pecm {

namespace {

template <class K, int D>
void divergence(StageContext<D>& s) {
  double* divv = s.field(Field::VelocityDivergence);
  parallelFor(s.n, [&](std::size_t i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const Vec<D> vi = s.velocity(static_cast<Index>(i));
    const double hi = s.h[i];
    double sum = 0.0;
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const Index j = pair.j;
      sum += s.volume(j) * (s.velocity(j) - vi).dot(kernelGradient<K>(pair));
    });
    divv[i] = sum;
  });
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
