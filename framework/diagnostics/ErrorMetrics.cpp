#include "framework/diagnostics/ErrorMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pecm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::array<double, 4> values(const FluidState& q) {
  return {q.rho, q.u, q.p, q.e};
}

}  // namespace

RiemannErrors riemannErrors(const RiemannProblem& problem, const io::SnapshotView& s, int D) {
  RiemannErrors r;
  std::array<double, 4> sum{};
  double volume = 0.0, plainRho = 0.0;
  // The exact range over the domain: the fans are monotone between the outer and star states,
  // so the extremes are among those (and the cavity's zeros).
  const ExactRiemannSolver& solver = problem.solver();
  std::array<double, 4> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  std::vector<FluidState> states = {solver.left().outer, solver.left().star, solver.right().star,
                                    solver.right().outer};
  if (solver.cavity()) states.push_back({0.0, solver.left().star.u, 0.0, 0.0});
  for (const FluidState& q : states) {
    const auto v = values(q);
    for (int k = 0; k < 4; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    const double x = s.x[D * i];
    if (x < problem.lo() || x > problem.hi()) continue;
    const double V = s.m[i] / s.rho[i];
    const auto exact = values(problem.at(x, s.time));
    const std::array<double, 4> q = {s.rho[i], s.v[D * i], s.p[i], s.e[i]};
    for (int k = 0; k < 4; ++k) sum[k] += V * std::abs(q[k] - exact[k]);
    volume += V;
    plainRho += std::abs(q[0] - exact[0]);
    ++r.count;
  }
  r.meanAbsRho = r.count > 0 ? plainRho / static_cast<double>(r.count) : kNaN;
  for (int k = 0; k < 4; ++k) {
    r.l1[k] = volume > 0.0 ? sum[k] / volume : kNaN;
    const double range = hi[k] - lo[k];
    r.l1n[k] = range > 0.0 ? r.l1[k] / range : kNaN;
  }
  return r;
}

double interfaceGap(const io::SnapshotView& s, int D, int leftId, int rightId) {
  std::size_t last = s.n, first = s.n;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double x = s.x[D * i];
    if (s.matter[i] == leftId && (last == s.n || x > s.x[D * last])) last = i;
    if (s.matter[i] == rightId && (first == s.n || x < s.x[D * first])) first = i;
  }
  if (last == s.n || first == s.n) return kNaN;
  // The local spacing: a particle's volume to the power 1/D (its width along x on a lattice).
  auto width = [&](std::size_t i) {
    const double V = s.m[i] / s.rho[i];
    return D == 1 ? V : std::pow(V, 1.0 / D);
  };
  const double spacing = 0.5 * (width(last) + width(first));
  return (s.x[D * first] - s.x[D * last]) / spacing;
}

double centerOverheat(const RiemannProblem& problem, const io::SnapshotView& s, int D,
                      const double* initialX, double spacing) {
  const ExactRiemannSolver& solver = problem.solver();
  if (solver.left().wave != ExactRiemannSolver::Wave::Rarefaction ||
      solver.right().wave != ExactRiemannSolver::Wave::Rarefaction) {
    return kNaN;
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.n; ++i) {
    // The particles that started within 10 spacings of the interface, wherever they are now
    // (next to the contact, or at the edges of a cavity).
    if (std::abs(initialX[D * i] - problem.interface()) > 10.0 * spacing) continue;
    const double e0 = s.matter[i] == problem.left().id() ? problem.left().initialEnergy()
                                                         : problem.right().initialEnergy();
    const double e = problem.at(s.x[D * i], s.time).e;
    worst = std::max(worst, (s.e[i] - e) / e0);
  }
  return std::isinf(worst) ? kNaN : worst;
}

}  // namespace pecm
