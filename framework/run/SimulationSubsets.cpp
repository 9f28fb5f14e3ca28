// The right-hand side of a Simulation under individual time steps (BinnedLeapfrogIntegrator):
// the rates of a subset of the particles, each one's own stable step, and the real
// neighbours the integrator's limiter reads.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/core/Eos.hpp"
#include "framework/run/Collective.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

template <int D>
void Simulation<D>::rhsSubset(double t, const double* y, double* ydot,
                              std::span<const Index> active, double* ownStep) {
  // A subset unless every particle of every rank is active (the whole cloud's evaluation, as
  // on one rank); a rank may have none active.
  const auto activeAll = Communicator::world().sum(static_cast<std::int64_t>(active.size()));
  stage_.subset = activeAll != static_cast<std::int64_t>(globalParticles_);
  stage_.active = active;
  stage_.ownStep = ownStep;
  rhs(t, y, ydot);
  stage_.subset = false;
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
  // The remote ghosts (n + r, r below this) stand for their owners' particles.
  const auto remote = static_cast<Index>(cloud_.ghosts.remoteCount());
  const auto& images = cloud_.ghosts.images();
  for (Index j : neighbors_.neighbors(i)) {
    while (j >= n + remote) j = images[static_cast<std::size_t>(j - n)].source;
    out.push_back(j);
  }
}

template <int D>
BinnedLeapfrogIntegrator::Ranks Simulation<D>::binRanks() {
  BinnedLeapfrogIntegrator::Ranks ranks;
  if (!distributed_) return ranks;
  ranks.remoteCount = [this] { return cloud_.ghosts.remoteCount(); };
  ranks.toGhosts = [this](int* a) { cloud_.ghosts.fillRemote(a, cloud_.size()); };
  ranks.toOwners = [this](int* a) {
    halo_.returnToOwners(a, sizeof(int), cloud_.size(), returned_);
    const std::vector<std::size_t>& sent = halo_.sentIndex();
    for (std::size_t k = 0; k < sent.size(); ++k) {
      int level = 0;
      std::memcpy(&level, returned_.data() + k * sizeof(int), sizeof(int));
      a[sent[k]] = std::max(a[sent[k]], level);
    }
  };
  ranks.section = [](const std::function<void()>& f) { collectively(f); };
  ranks.id = [this](std::size_t i) { return cloud_.id[i]; };
  return ranks;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
