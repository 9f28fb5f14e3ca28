// The right-hand side of a Simulation under individual time steps (BinnedLeapfrogIntegrator):
// the rates of a subset of the particles, each one's own stable step, and the real
// neighbours the integrator's limiter reads.
#include <algorithm>
#include <span>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/core/Eos.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

template <int D>
void Simulation<D>::rhsSubset(double t, const double* y, double* ydot,
                              std::span<const Index> active, double* ownStep) {
  stage_.active = active.size() == cloud_.size() ? std::span<const Index>() : active;
  stage_.ownStep = ownStep;
  rhs(t, y, ydot);
  stage_.active = {};
  stage_.ownStep = nullptr;
  // What set the smallest of these steps, for the messages of a run that stops.
  stepLimit_ = scheduler_->stableTimeStep();
  // Each active particle's energy-positivity limit (energyLimitedStep's, per particle).
  const auto& L = cloud_.layout;
  const double* e = L.e(y);
  const double* v = L.v(y);
  const double* rho = densitySummation_ ? stage_.rho : L.rho(y);
  parallelFor(active.size(), [&](std::size_t k) {
    const auto i = static_cast<std::size_t>(active[k]);
    const double de = stage_.de[i];
    if (!(de < 0.0)) return;
    const Eos& eos = matterView_[static_cast<std::size_t>(cloud_.matter[i])]->eos();
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += v[D * i + d] * v[D * i + d];
    ownStep[i] =
        std::min(ownStep[i], energyPositivityStep(e[i], eos.minimumEnergy(rho[i]), v2, de));
  });
}

template <int D>
void Simulation<D>::realNeighbours(std::size_t i, std::vector<Index>& out) {
  const Index owner = static_cast<Index>(i);
  neighbors_.gather({&owner, 1});  // a woken particle's list may not be gathered yet
  out.clear();
  const auto n = static_cast<Index>(cloud_.size());
  const auto& images = cloud_.ghosts.images();
  for (Index j : neighbors_.neighbors(i)) {
    while (j >= n) j = images[static_cast<std::size_t>(j - n)].source;
    out.push_back(j);
  }
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
