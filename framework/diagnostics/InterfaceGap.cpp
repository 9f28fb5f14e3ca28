#include "framework/diagnostics/InterfaceGap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/neighbors/NeighborList.hpp"

namespace pecm {

namespace {

// Squared distance of particles i and j.
double distance2(const double* x, int D, std::size_t i, std::size_t j) {
  double r2 = 0.0;
  for (int d = 0; d < D; ++d) r2 += (x[D * i + d] - x[D * j + d]) * (x[D * i + d] - x[D * j + d]);
  return r2;
}

// For each particle of `set`, the nearest particle of another matter (index, squared distance;
// index n if there is none). The neighbour list of the set's particles within `range` of the
// whole cloud finds it where the gap is narrower than `range`; the few wider gaps fall back to a
// scan of every particle.
template <int Dim>
std::vector<std::pair<std::size_t, double>> nearestOthers(const double* x,
                                                          const std::int32_t* matter, std::size_t n,
                                                          const std::vector<Index>& set,
                                                          double range) {
  const std::size_t k = set.size();
  // The set's particles first (the list's owners), then the whole cloud.
  std::vector<double> points(Dim * (k + n));
  for (std::size_t q = 0; q < k; ++q) {
    std::copy_n(x + Dim * static_cast<std::size_t>(set[q]), Dim, points.begin() + Dim * q);
  }
  std::copy_n(x, Dim * n, points.begin() + Dim * k);
  NeighborList<Dim> list;
  list.build(points, k, k + n, range, 0.0);
  std::vector<std::pair<std::size_t, double>> nearest(k, {n, kInfinity});
  for (std::size_t q = 0; q < k; ++q) {
    const auto i = static_cast<std::size_t>(set[q]);
    auto& [at, best] = nearest[q];
    for (Index listed : list.neighbors(q)) {
      if (static_cast<std::size_t>(listed) < k) continue;  // a copy of a set particle
      const std::size_t j = static_cast<std::size_t>(listed) - k;
      if (matter[j] == matter[i]) continue;
      const double r2 = distance2(x, Dim, i, j);
      if (r2 < best) best = r2, at = j;
    }
    if (at < n) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (matter[j] == matter[i]) continue;
      const double r2 = distance2(x, Dim, i, j);
      if (r2 < best) best = r2, at = j;
    }
  }
  return nearest;
}

template <int Dim>
std::vector<Index> interfaceSet(const double* x, const std::int32_t* matter, std::size_t n,
                                double spacing) {
  NeighborList<Dim> list;
  const double range = 1.25 * spacing;
  list.build({x, Dim * n}, n, n, range, 0.0);
  std::vector<Index> set;
  for (std::size_t i = 0; i < n; ++i) {
    for (Index j : list.neighbors(i)) {
      const auto jj = static_cast<std::size_t>(j);
      if (matter[jj] == matter[i]) continue;
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += std::pow(x[Dim * i + d] - x[Dim * jj + d], 2);
      if (r2 <= range * range) {
        set.push_back(static_cast<Index>(i));
        break;
      }
    }
  }
  return set;
}

}  // namespace

InterfaceGapTracker::InterfaceGapTracker(const double* x, const std::int32_t* matter, std::size_t n,
                                         int D, double spacing)
    : dimension_(D), spacing_(spacing) {
  set_ = D == 1   ? interfaceSet<1>(x, matter, n, spacing)
         : D == 2 ? interfaceSet<2>(x, matter, n, spacing)
                  : interfaceSet<3>(x, matter, n, spacing);
}

InterfaceGapTracker::Gap InterfaceGapTracker::measure(const io::SnapshotView& s) const {
  const int D = dimension_;
  auto width = [&](std::size_t i) { return std::pow(s.m[i] / s.rho[i], 1.0 / D); };
  const double range = kSearchSpacings * spacing_;
  const auto nearest = D == 1   ? nearestOthers<1>(s.x, s.matter, s.n, set_, range)
                       : D == 2 ? nearestOthers<2>(s.x, s.matter, s.n, set_, range)
                                : nearestOthers<3>(s.x, s.matter, s.n, set_, range);
  Gap g;
  g.max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (std::size_t q = 0; q < set_.size(); ++q) {
    const auto i = static_cast<std::size_t>(set_[q]);
    const auto [j, r2] = nearest[q];
    if (j == s.n) continue;
    const double gap = std::sqrt(r2) / (0.5 * (width(i) + width(j)));
    sum += gap;
    if (gap > g.max) g.max = gap, g.worst = set_[q];
  }
  g.mean = set_.empty() ? std::numeric_limits<double>::quiet_NaN()
                        : sum / static_cast<double>(set_.size());
  if (set_.empty()) g.max = std::numeric_limits<double>::quiet_NaN();
  return g;
}

}  // namespace pecm
