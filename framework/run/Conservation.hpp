#pragma once
// Conservation totals of the real particles: mass, momentum, kinetic, internal and total energy.
// The sums run particle by particle in the cloud's order; a distributed run's continue from
// rank to rank over the ranks' blocks of ids (Communicator::accumulateInRankOrder), so they are
// the one-rank sums.
#include <cmath>

#include "framework/io/OutputTypes.hpp"
#include "framework/run/ParticleCloud.hpp"

namespace pecm {

// Adds the cloud's particles to r's sums (mass, momentum, kinetic, internal).
template <int D>
void addConservationSums(const ParticleCloud<D>& cloud, io::HistoryRow& r) {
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
}

template <int D>
io::HistoryRow conservationTotals(const ParticleCloud<D>& cloud, double t) {
  io::HistoryRow r;
  r.time = t;
  addConservationSums(cloud, r);
  r.total = r.kinetic + r.internal;
  if (const double* external = cloud.layout.external(cloud.state.data())) r.external = *external;
  return r;
}

// Sum of m |v|: the scale against which momentum changes are measured (added to s).
template <int D>
double momentumScale(const ParticleCloud<D>& cloud, double s = 0.0) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += cloud.v()[D * i + d] * cloud.v()[D * i + d];
    s += cloud.m[i] * std::sqrt(v2);
  }
  return s;
}

}  // namespace pecm
