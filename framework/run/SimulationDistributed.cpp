// The distributed parts of a Simulation (docs/distributed.md): the partition of the cloud
// among the ranks, the migrations, the rebalancing, and the order keys that give
// every rank's neighbour sums the one-rank order (the blocks and the gathering of the one-rank
// order: SimulationBlocks.cpp).
#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/run/Collective.hpp"
#include "framework/run/Conservation.hpp"
#include "framework/run/Decomposition.hpp"
#include "framework/run/RunGuards.hpp"
#include "framework/run/Simulation.hpp"
#include "framework/time/TimeIntegrator.hpp"

namespace pecm {

template <int D>
void Simulation<D>::distribute() {
  const Communicator& comm = Communicator::world();
  globalParticles_ = cloud_.size();
  wholeInitialX_ = initialX_;
  if (!comm.distributed()) return;
  wholeMatter_ = cloud_.matter;
  serial_ = cloud_.id;
  distributed_ = true;
  decomposition_ = std::make_unique<Decomposition>(cloud_.x(), cloud_.size(), D);
  std::vector<Index> keep;
  for (std::size_t i = 0; i < cloud_.size(); ++i) {
    if (decomposition_->owners()[i] == comm.rank()) keep.push_back(static_cast<Index>(i));
  }
  keepParticles(keep);
  migratedFrom_.assign(cloud_.x(), cloud_.x() + D * cloud_.size());
}

template <int D>
void Simulation<D>::migrateIfMoved(RunContext& run, double t) {
  if (!distributed_) return;
  if (rebalanceIfUneven(run, t)) return;
  const Communicator& comm = Communicator::world();
  const std::size_t n = cloud_.size();
  const double* x = cloud_.x();
  double moved = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += std::pow(x[D * i + d] - migratedFrom_[D * i + d], 2);
    moved = std::max(moved, std::sqrt(r2));
  }
  if (comm.max(moved) <= 0.5 * skinFactor_ * range_) return;
  std::vector<int> dest(n);
  bool leaves = false;
  for (std::size_t i = 0; i < n; ++i) {
    dest[i] = decomposition_->owner(x + D * i);
    leaves |= dest[i] != comm.rank();
  }
  if (!comm.any(leaves)) {
    migratedFrom_.assign(x, x + D * n);
    return;
  }
  moveParticles(run, t, dest);
  ++migrations_;
}

template <int D>
bool Simulation<D>::rebalanceIfUneven(RunContext& run, double t) {
  if (scene_.rebalance < 1.0) return false;
  const Communicator& comm = Communicator::world();
  // A particle's work: its neighbours at the last build (the lists are kept until the next),
  // and itself.
  const std::size_t n = cloud_.size();
  std::vector<double> work(n, 1.0);
  const std::size_t listed = std::min(n, neighbors_.ownerCount());
  for (std::size_t i = 0; i < listed; ++i) {
    if (neighbors_.gathered(i)) work[i] += static_cast<double>(neighbors_.neighbors(i).size());
  }
  double mine = 0.0;
  for (double w : work) mine += w;
  const double largest = comm.max(mine);
  const double mean = comm.sum(mine) / comm.size();
  if (!(largest > scene_.rebalance * mean)) return false;
  decomposition_ = std::make_unique<Decomposition>(cloud_.x(), serial_.data(), work.data(), n, D);
  std::vector<int> dest(n);
  for (std::size_t i = 0; i < n; ++i) dest[i] = decomposition_->owner(cloud_.x() + D * i);
  moveParticles(run, t, dest);
  ++rebalances_;
  return true;
}

template <int D>
void Simulation<D>::moveParticles(RunContext& run, double t, const std::vector<int>& dest) {
  TimeIntegrator& old = run.integrator();
  run.carriedUpdates += old.particleUpdates(cloud_.size());  // this rank's, before the move
  migrate(dest);
  run.carriedRhs += old.rhsEvaluations();
  run.carriedImplicit += old.implicitEvaluations();
  run.carriedLinear += old.linearIterations();
  run.carriedRejected += old.rejectedSteps();
  const long steps = old.steps();
  *run.stepper = makeIntegrator(t);
  run.integrator().setSteps(steps);
  if (!(D == 1 && scene_.guards.particleOrder)) run.guards->start(initialX_.data(), cloud_.size());
}

template <int D>
void Simulation<D>::migrate(const std::vector<int>& dest) {
#ifdef PECM_WITH_MPI
  const Communicator& comm = Communicator::world();
  const std::size_t n = cloud_.size();
  // One row of doubles per particle: serial, x, v, rho, e, m, h, matter, region, x0, summed rho,
  // p, id.
  constexpr std::size_t kRow = 10 + 3 * D;
  auto pack = [&](std::size_t i, double* r) {
    r[0] = static_cast<double>(serial_[i]);
    r[9 + 3 * D] = static_cast<double>(cloud_.id[i]);
    for (int d = 0; d < D; ++d) {
      r[1 + d] = cloud_.x()[D * i + d];
      r[1 + D + d] = cloud_.v()[D * i + d];
      r[7 + 2 * D + d] = initialX_[D * i + d];
    }
    r[1 + 2 * D] = cloud_.rho()[i];
    r[2 + 2 * D] = cloud_.e()[i];
    r[3 + 2 * D] = cloud_.m[i];
    r[4 + 2 * D] = cloud_.h[i];
    r[5 + 2 * D] = cloud_.matter[i];
    r[6 + 2 * D] = cloud_.region[i];
    r[7 + 3 * D] = summedRho_[i];
    r[8 + 3 * D] = cloud_.p[i];
  };
  const auto ranks = static_cast<std::size_t>(comm.size());
  std::vector<int> sendCounts(ranks, 0), recvCounts(ranks, 0), sendOffsets(ranks, 0),
      recvOffsets(ranks, 0);
  for (std::size_t i = 0; i < n; ++i) sendCounts[static_cast<std::size_t>(dest[i])] += kRow;
  for (std::size_t q = 1; q < ranks; ++q) sendOffsets[q] = sendOffsets[q - 1] + sendCounts[q - 1];
  std::vector<double> sendRows(kRow * n);
  std::vector<int> fill = sendOffsets;
  for (std::size_t i = 0; i < n; ++i) {
    pack(i, sendRows.data() + fill[static_cast<std::size_t>(dest[i])]);
    fill[static_cast<std::size_t>(dest[i])] += kRow;
  }
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (std::size_t q = 1; q < ranks; ++q) recvOffsets[q] = recvOffsets[q - 1] + recvCounts[q - 1];
  std::vector<double> rows(static_cast<std::size_t>(recvOffsets.back() + recvCounts.back()));
  MPI_Alltoallv(sendRows.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE, rows.data(),
                recvCounts.data(), recvOffsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  // In the one-rank order (grouped by matter).
  const std::size_t k = rows.size() / kRow;
  std::vector<std::size_t> order(k);
  for (std::size_t q = 0; q < k; ++q) order[q] = q;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return rows[kRow * a] < rows[kRow * b]; });
  const StateLayout<D> old = cloud_.layout;
  StateLayout<D> now = old;
  now.n = k;
  std::vector<double> state(now.size());
  if (old.extra) *now.external(state.data()) = *old.external(cloud_.state.data());
  cloud_.m.resize(k);
  cloud_.h.resize(k);
  cloud_.matter.resize(k);
  cloud_.region.resize(k);
  cloud_.id.resize(k);
  serial_.resize(k);
  cloud_.p.resize(k);
  cloud_.c.resize(k);
  initialX_.resize(D * k);
  summedRho_.resize(k);
  for (std::size_t q = 0; q < k; ++q) {
    const double* r = rows.data() + kRow * order[q];
    serial_[q] = static_cast<std::int64_t>(r[0]);
    cloud_.id[q] = static_cast<std::int64_t>(r[9 + 3 * D]);
    for (int d = 0; d < D; ++d) {
      now.x(state.data())[D * q + d] = r[1 + d];
      now.v(state.data())[D * q + d] = r[1 + D + d];
      initialX_[D * q + d] = r[7 + 2 * D + d];
    }
    now.rho(state.data())[q] = r[1 + 2 * D];
    now.e(state.data())[q] = r[2 + 2 * D];
    cloud_.m[q] = r[3 + 2 * D];
    cloud_.h[q] = r[4 + 2 * D];
    cloud_.matter[q] = static_cast<std::int32_t>(r[5 + 2 * D]);
    cloud_.region[q] = static_cast<std::int32_t>(r[6 + 2 * D]);
    summedRho_[q] = r[7 + 3 * D];
    cloud_.p[q] = r[8 + 3 * D];
  }
  cloud_.layout = now;
  cloud_.state = std::move(state);
  radius_.resize(k);
  for (std::size_t q = 0; q < k; ++q) radius_[q] = support_ * cloud_.h[q];
  scratchRates_.assign(cloud_.layout.size(), 0.0);
  if (!updateRanges()) throw std::logic_error("a migration left the cloud out of matter order");
  migratedFrom_.assign(cloud_.x(), cloud_.x() + D * k);
  rhsSummation_.valid = false;
  neighbors_.invalidate();
  haveRates_ = false;
#else
  (void)dest;
#endif
}

template <int D>
void Simulation<D>::repartition(const double* x) {
  if (!distributed_) return;
  decomposition_ = std::make_unique<Decomposition>(x, globalParticles_, D);
  std::vector<int> dest(cloud_.size());
  for (std::size_t i = 0; i < cloud_.size(); ++i) {
    dest[i] = decomposition_->owners()[static_cast<std::size_t>(serial_[i])];
  }
  migrate(dest);
}

template <int D>
void Simulation<D>::keepParticles(const std::vector<Index>& keep) {
  const std::size_t k = keep.size();
  auto restrict = [&](auto& data, std::size_t width) {
    using T = typename std::remove_reference_t<decltype(data)>::value_type;
    std::vector<T> kept(width * k);
    for (std::size_t q = 0; q < k; ++q) {
      const auto i = static_cast<std::size_t>(keep[q]);
      std::copy(data.begin() + static_cast<std::ptrdiff_t>(width * i),
                data.begin() + static_cast<std::ptrdiff_t>(width * (i + 1)),
                kept.begin() + static_cast<std::ptrdiff_t>(width * q));
    }
    data = std::move(kept);
  };
  // The state's blocks, each restricted on its own.
  const StateLayout<D> old = cloud_.layout;
  std::vector<double> state(old.size() - old.n * (2 * D + 2) + k * (2 * D + 2));
  StateLayout<D> now = old;
  now.n = k;
  for (std::size_t q = 0; q < k; ++q) {
    const auto i = static_cast<std::size_t>(keep[q]);
    for (int d = 0; d < D; ++d) {
      now.x(state.data())[D * q + d] = old.x(cloud_.state.data())[D * i + d];
      now.v(state.data())[D * q + d] = old.v(cloud_.state.data())[D * i + d];
    }
    now.rho(state.data())[q] = old.rho(cloud_.state.data())[i];
    now.e(state.data())[q] = old.e(cloud_.state.data())[i];
  }
  if (old.extra) *now.external(state.data()) = *old.external(cloud_.state.data());
  cloud_.layout = now;
  cloud_.state = std::move(state);
  restrict(cloud_.m, 1);
  restrict(cloud_.h, 1);
  restrict(cloud_.matter, 1);
  restrict(cloud_.p, 1);
  restrict(cloud_.c, 1);
  restrict(cloud_.id, 1);
  restrict(serial_, 1);
  restrict(cloud_.region, 1);
  restrict(initialX_, D);
  restrict(summedRho_, 1);
  radius_.resize(k);
  for (std::size_t q = 0; q < k; ++q) radius_[q] = support_ * cloud_.h[q];
  scratchRates_.assign(cloud_.layout.size(), 0.0);
  if (!updateRanges()) throw std::logic_error("the partition left the cloud out of matter order");
  neighbors_.invalidate();
  haveRates_ = false;
}

template <int D>
void Simulation<D>::makeOrderKeys(const std::vector<std::size_t>& firstImage) {
  const std::size_t n = cloud_.size();
  const auto& images = cloud_.ghosts.images();
  const std::size_t all = n + images.size();
  orderKeys_.resize(all);
  for (std::size_t i = 0; i < n; ++i) orderKeys_[i] = {0, serial_[i], 0};
  const auto& remote = halo_.remoteIds();
  for (std::size_t r = 0; r < remote.size(); ++r) orderKeys_[n + r] = {0, remote[r], 0};
  // Boundary b made the images [firstImage[b], firstImage[b + 1]); the images of one source
  // that one boundary made are consecutive, and numbered in order (the variant).
  for (std::size_t b = 0; b + 1 < firstImage.size(); ++b) {
    for (std::size_t k = firstImage[b]; k < firstImage[b + 1]; ++k) {
      const auto source = static_cast<std::size_t>(images[k].source);
      const NeighborOrderKey& s = orderKeys_[source];
      int depth = 0;
      for (std::uint32_t c = s.chain; c != 0; c <<= 4) ++depth;
      std::uint32_t variant = 0;
      for (std::size_t p = k; p > firstImage[b] && images[p - 1].source == images[k].source; --p) {
        ++variant;
      }
      if (depth >= 6 || variant >= 16 || b >= 15) {
        throw std::logic_error("order key: too many images of one point");
      }
      NeighborOrderKey key;
      key.chain = (static_cast<std::uint32_t>(1 + b) << 20) | (s.chain >> 4);
      key.id = s.id;
      key.variant = s.variant | (variant << (20 - 4 * depth));
      orderKeys_[n + k] = key;
    }
  }
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
