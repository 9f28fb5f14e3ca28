#include "physics/common/DensitySummation.hpp"

#include "framework/base/Parallel.hpp"

namespace pecm {

namespace {

template <class K, int D>
void sum(StageContext<D>& s, std::vector<double>& rho) {
  rho.resize(s.n);
  const double support2 = K::kSupport * K::kSupport;
  parallelFor(s.n, [&](std::size_t i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double hi = s.h[i];
    double r = s.m[i] * kernelValue<K, D>(0.0, hi);
    for (Index j : s.neighbors->neighbors(i)) {
      const double r2 = (xi - s.position(j)).squaredNorm();
      const double hij = 0.5 * (hi + s.h[j]);
      if (r2 >= support2 * hij * hij) continue;
      r += s.m[j] * kernelValue<K, D>(std::sqrt(r2), hij);
    }
    rho[i] = r;
  });
}

}  // namespace

template <int D>
void DensitySummation<D>::evaluate(StageContext<D>& s) {
  std::visit([&](auto k) { sum<decltype(k), D>(s, rho_); }, s.kernel);
  s.rho = rho_.data();
  s.ghosts->setDensity(rho_.data(), s.n, s.m);
}

template class DensitySummation<1>;
template class DensitySummation<2>;
template class DensitySummation<3>;

}  // namespace pecm
