#include "framework/diagnostics/RadialMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pecm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

RadialReport radialErrors(const RadialProblem& problem, const io::SnapshotView& s, int D,
                          double bin) {
  RadialReport out;
  const double t = s.time;
  const double rMax = problem.measureRadius(t);
  const double rs = problem.shockRadius(t);
  out.measureRadius = rMax;
  out.shockRadiusExact = rs;
  out.plateauRhoExact = problem.postShockDensity(t);

  // The exact range of each field over [bin / 2, R_m], sampled (both profiles are piecewise
  // smooth and their extremes lie at the center, at the shock or at R_m; Sedov's e diverges at
  // the center, so the range starts half a shell out).
  std::array<double, 4> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  const int samples = 2000;
  for (int k = 0; k <= samples; ++k) {
    const double r = rMax * k / samples;
    for (double q : {r, std::min(rMax, rs * (1.0 - 1e-12)), std::min(rMax, rs * (1.0 + 1e-12))}) {
      const FluidState e = problem.at(std::max(q, 0.5 * bin), t);
      const std::array<double, 4> v = {e.rho, e.u, e.p, e.e};
      for (int f = 0; f < 4; ++f) lo[f] = std::min(lo[f], v[f]), hi[f] = std::max(hi[f], v[f]);
    }
  }

  const std::size_t bins = std::max<std::size_t>(1, static_cast<std::size_t>(rMax / bin) + 1);
  std::vector<double> binSum(bins, 0.0);
  std::vector<long> binCount(bins, 0);
  std::array<double, 4> sum{};
  double volume = 0.0, plainRho = 0.0;
  double plateauSum = 0.0, centerSum = 0.0, centerExact = 0.0;
  long plateauCount = 0, centerCount = 0;
  double nearest = std::numeric_limits<double>::infinity();
  double nearestRho = kNaN, nearestExact = kNaN;
  RiemannErrors& r = out.errors;
  for (std::size_t i = 0; i < s.n; ++i) {
    double r2 = 0.0, vr = 0.0;
    for (int a = 0; a < D; ++a) {
      const double d = s.x[D * i + a] - problem.center()[a];
      r2 += d * d;
      vr += s.v[D * i + a] * d;
    }
    const double radius = std::sqrt(r2);
    if (radius > rMax) continue;
    if (radius > 0.0) vr /= radius;
    const FluidState e = problem.at(std::max(radius, 1e-12 * rMax), t);
    const double V = s.m[i] / s.rho[i];
    const std::array<double, 4> q = {s.rho[i], vr, s.p[i], s.e[i]};
    const std::array<double, 4> x = {e.rho, e.u, e.p, e.e};
    for (int f = 0; f < 4; ++f) sum[f] += V * std::abs(q[f] - x[f]);
    volume += V;
    plainRho += std::abs(q[0] - x[0]);
    ++r.count;
    const auto b = std::min(bins - 1, static_cast<std::size_t>(radius / bin));
    binSum[b] += s.rho[i];
    ++binCount[b];
    if (radius > 0.3 * rs && radius < 0.7 * rs) plateauSum += s.rho[i], ++plateauCount;
    if (radius < 0.2 * rs) centerSum += s.rho[i], centerExact += e.rho, ++centerCount;
    if (radius < nearest) nearest = radius, nearestRho = s.rho[i], nearestExact = e.rho;
  }
  r.meanAbsRho = r.count > 0 ? plainRho / static_cast<double>(r.count) : kNaN;
  for (int f = 0; f < 4; ++f) {
    r.l1[f] = volume > 0.0 ? sum[f] / volume : kNaN;
    r.l1n[f] = hi[f] > lo[f] ? r.l1[f] / (hi[f] - lo[f]) : kNaN;
  }
  out.centerRho = centerCount > 0 ? centerSum / static_cast<double>(centerCount) : nearestRho;
  out.centerRhoExact =
      centerCount > 0 ? centerExact / static_cast<double>(centerCount) : nearestExact;

  // The binned profile: its peak, and its outermost half-height crossing.
  std::vector<double> mid, rho;
  for (std::size_t b = 0; b < bins; ++b) {
    if (binCount[b] == 0) continue;
    mid.push_back((static_cast<double>(b) + 0.5) * bin);
    rho.push_back(binSum[b] / static_cast<double>(binCount[b]));
  }
  double peak = -std::numeric_limits<double>::infinity();
  for (double q : rho) peak = std::max(peak, q);
  out.plateauRho = problem.kind() == RadialProblem::Kind::Noh
                       ? (plateauCount > 0 ? plateauSum / static_cast<double>(plateauCount) : kNaN)
                       : (rho.empty() ? kNaN : peak);
  out.shockRadius = kNaN;
  const double half = 0.5 * (problem.preShockDensity(t) + peak);
  // No crossing inside the measured ball (the outermost shell is above half height: the shock is
  // smeared beyond the ball, or has left it) leaves NaN: no shock radius is measured.
  for (std::size_t k = rho.size(); k-- > 0;) {
    if (rho[k] < half) continue;
    if (k + 1 < rho.size()) {
      const double w = (rho[k] - half) / (rho[k] - rho[k + 1]);
      out.shockRadius = mid[k] + w * (mid[k + 1] - mid[k]);
    }
    break;
  }
  return out;
}

}  // namespace pecm
