#include "framework/run/RunGuards.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "framework/base/Errors.hpp"

namespace pecm {

template <int D>
RunGuards<D>::RunGuards(const GuardSettings& settings,
                        const std::vector<const SubstantialMatter*>& matters, double period)
    : settings_(settings), matters_(matters), period_(period) {}

template <int D>
void RunGuards<D>::start(const double* x0, std::size_t n) {
  order_.clear();
  if (D != 1 || !settings_.particleOrder) return;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), Index{0});
  std::stable_sort(order_.begin(), order_.end(), [x0](Index a, Index b) { return x0[a] < x0[b]; });
}

template <int D>
void RunGuards<D>::checkOrder(const ParticleCloud<D>& cloud, double t, long step) {
  const double* x = cloud.x();
  const std::size_t n = order_.size();
  if (n < 2) return;
  // Neighbours in the initial order; in a periodic domain (cyclic order, the last particle's
  // right neighbour is the first) separations are minimum images.
  const bool periodic = period_ > 0.0;
  const std::size_t pairs = periodic ? n : n - 1;
  double deepest = 0.0;
  std::size_t where = n;
  for (std::size_t k = 0; k < pairs; ++k) {
    const Index a = order_[k], b = order_[(k + 1) % n];
    double gap = x[b] - x[a];
    if (periodic) gap -= period_ * std::round(gap / period_);  // minimum image
    if (gap < 0.0) {
      const double depth = -gap / (0.5 * (cloud.h[a] + cloud.h[b]));
      if (depth > deepest) {
        deepest = depth;
        where = k;
      }
    }
  }
  if (where == n) return;
  ++inversionSteps_;
  maxDepth_ = std::max(maxDepth_, deepest);
  if (deepest <= settings_.orderTolerance) return;
  const Index a = order_[where], b = order_[(where + 1) % n];
  auto matter = [&](Index i) { return matters_[static_cast<std::size_t>(cloud.matter[i])]; };
  std::ostringstream s;
  s.precision(8);
  s << "particles passed each other at t = " << t << " s, step " << step << ": particle " << a
    << " of matter '" << matter(a)->name() << "' (x = " << x[a] << " m, v = " << cloud.v()[a]
    << " m/s) is " << deepest
    << " smoothing lengths right of its initial right neighbour, particle " << b << " of matter '"
    << matter(b)->name() << "' (x = " << x[b] << " m, v = " << cloud.v()[b]
    << " m/s), more than [guards] order_tolerance = " << settings_.orderTolerance;
  if (matter(a) != matter(b)) {
    s << "; likely cause: the two matters interpenetrate, the method's pressure at the contact "
         "does not keep them apart (the acoustic contact state, pair_state = "
         "\"riemann-interface\" in the method's table, or a higher-order correction may)";
  } else {
    s << "; likely cause: the method lets particles of one matter cross (too little viscosity "
         "for this shock, or a step above the method's stable CFL)";
  }
  s << ". Set [guards] particle_order = false to let the run go on";
  throw UnstableError(s.str());
}

template <int D>
void RunGuards<D>::afterStep(const ParticleCloud<D>& cloud, double t, long step, double stableDt,
                             double cfl, const std::string& stepLimitText) {
  if (!order_.empty()) checkOrder(cloud, t, step);
  if (firstStableDt_ == 0.0) firstStableDt_ = stableDt;
  if (stableDt < settings_.collapse * firstStableDt_) {
    std::ostringstream s;
    s.precision(6);
    s << "the time step collapsed at t = " << t << " s, step " << step << ": the stable step "
      << stableDt << " s is below " << settings_.collapse << " of the first one (" << firstStableDt_
      << " s); " << stepLimitText << "; likely cause: " << likelyCause(cfl);
    throw UnstableError(s.str());
  }
}

template <int D>
std::string RunGuards<D>::likelyCause(double cfl) {
  std::ostringstream s;
  if (cfl > 0.5) {
    s << "integrator.cfl = " << cfl
      << " is above the paper's 0.5, and a smaller step may hold this run (docs/stability.md "
         "maps which runs stop at which CFL)";
  } else {
    s << "the method does not hold this flow at this resolution (a shock, rarefaction or "
         "contact it does not resolve); docs/stability.md maps where each method stops";
  }
  return s.str();
}

template class RunGuards<1>;
template class RunGuards<2>;
template class RunGuards<3>;

}  // namespace pecm
