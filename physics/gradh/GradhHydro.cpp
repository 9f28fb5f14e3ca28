#include "physics/gradh/GradhHydro.hpp"

#include <algorithm>
#include <cmath>

#include "framework/scene/Scene.hpp"
#include "physics/common/HydroSweep.hpp"
#include "physics/common/TwoKernelPair.hpp"
#include "physics/gradh/GradhDensity.hpp"

namespace pecm {

template <int D>
GradhHydro<D>::GradhHydro(const RunSetup<D>& setup) {
  if (const auto o = setup.scene.root.optionalTable("sph-gradh")) {
    alpha_ = o->positive("alpha", alpha_, /*allowZero=*/true);
    options_.beta = o->positive("beta", options_.beta, /*allowZero=*/true);
    balsara_ = o->boolean("balsara", balsara_);
    options_.alphaU = o->positive("alpha_u", options_.alphaU, /*allowZero=*/true);
  }
  omega_ = setup.fields->at(GradhDensity<D>::kOmegaField, kName);
  curl_ = setup.fields->at(GradhDensity<D>::kCurlField, kName);
}

template <int D>
FieldSet GradhHydro<D>::reads() const {
  return {Field::Position, Field::Velocity,           Field::Density,
          Field::Energy,   Field::Pressure,           Field::SoundSpeed,
          omega_,          Field::VelocityDivergence, curl_};
}

template <int D>
void GradhHydro<D>::prepare(const StageContext<D>& s) {
  A_.resize(s.nAll);
  alphaI_.resize(s.nAll);
  invH_.resize(s.nAll);
  const double* omega = s.field(omega_);
  const double* divv = s.field(Field::VelocityDivergence);
  const double* curl = s.field(curl_);
  for (std::size_t j = 0; j < s.nAll; ++j) {
    const double rho = s.density(static_cast<Index>(j));
    A_[j] = s.p[j] / (omega[j] * rho * rho);
    double f = 1.0;
    if (balsara_) {
      const double div = std::abs(divv[j]);
      const double floor = 1e-4 * s.c[j] / s.h[j];
      f = div > 0.0 ? div / (div + curl[j] + floor) : 0.0;
    }
    alphaI_[j] = alpha_ * f;
    invH_[j] = 1.0 / s.h[j];
  }
}

template <int D>
void GradhHydro<D>::evaluate(StageContext<D>& s) {
  prepare(s);
  std::visit([&](auto k) { sweep<decltype(k)>(s); }, s.kernel);
}

template <int D>
template <class K>
void GradhHydro<D>::sweep(StageContext<D>& s) {
  const GradhPairOptions options = options_;
  auto side = [&](Index j) {
    const std::size_t k = static_cast<std::size_t>(j);
    return GradhSide{s.m[k], s.density(j), A_[k], s.p[k], s.c[k], s.energy(j), alphaI_[k]};
  };
  stableStep_ = hydroSweep(s, /*summation=*/true, [&](std::size_t i) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double hi = s.h[i];
    const double hinvI = invH_[i];
    const GradhSide own = side(ii);
    OwnerRates<D> r;
    r.signal = 2.0 * own.c;
    TwoKernelPair<D> pair;
    for (Index j : s.neighbors->neighbors(i)) {
      const std::size_t k = static_cast<std::size_t>(j);
      if (!twoKernelPair<K, D>(Vec<D>(xi - s.position(j)), hi, s.h[k], hinvI, invH_[k], pair)) {
        continue;
      }
      const GradhPairRates<D> q = gradhPair<D>(options, own, side(j), pair.rhat,
                                               Vec<D>(vi - s.velocity(j)), pair.Fi, pair.Fj);
      r.dv += q.dv;
      r.de += q.de;
      r.signal = std::max(r.signal, q.signal);
    }
    return r;
  });
}

template class GradhHydro<1>;
template class GradhHydro<2>;
template class GradhHydro<3>;

}  // namespace pecm
