#pragma once
// Conservation totals of the real particles: mass, momentum, kinetic, internal and total energy.
#include <cmath>

#include "framework/io/OutputTypes.hpp"
#include "framework/run/ParticleCloud.hpp"

namespace pecm {

template <int D>
io::HistoryRow conservationTotals(const ParticleCloud<D>& cloud, double t) {
  io::HistoryRow r;
  r.time = t;
  const double* v = cloud.v();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double m = cloud.m[i];
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) {
      r.momentum[d] += m * v[D * i + d];
      v2 += v[D * i + d] * v[D * i + d];
    }
    r.mass += m;
    r.kinetic += 0.5 * m * v2;
    r.internal += m * cloud.e()[i];
  }
  r.total = r.kinetic + r.internal;
  if (const double* external = cloud.layout.external(cloud.state.data())) r.external = *external;
  return r;
}

// Sum of m |v|: the scale against which momentum changes are measured.
template <int D>
double momentumScale(const ParticleCloud<D>& cloud) {
  double s = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += cloud.v()[D * i + d] * cloud.v()[D * i + d];
    s += cloud.m[i] * std::sqrt(v2);
  }
  return s;
}

}  // namespace pecm
