// The one-rank order across the ranks of a distributed run (docs/distributed.md, item 8 and
// "What runs on ranks"): each rank's block of places in the one-rank cloud, the whole cloud
// gathered on rank 0, the history sums continued from rank to rank, and the regrouping by
// matter after a mass transfer, computed over the blocks.
#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/run/Conservation.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

namespace {

// Rank r's block of the N places of the one-rank cloud: [N r / R, N (r + 1) / R).
struct PlaceBlocks {
  std::size_t places;
  int ranks;
  std::size_t start(int r) const { return places * static_cast<std::size_t>(r) / ranks; }
  int of(std::size_t k) const {
    int r =
        static_cast<int>(k * static_cast<std::size_t>(ranks) / std::max<std::size_t>(places, 1));
    while (r + 1 < ranks && start(r + 1) <= k) ++r;
    while (r > 0 && start(r) > k) --r;
    return r;
  }
};

}  // namespace

template <int D>
std::vector<Index> Simulation<D>::regroupAcrossRanks() {
#ifdef PECM_WITH_MPI
  const Communicator& comm = Communicator::world();
  const std::size_t n = cloud_.size();
  const int ranks = comm.size();
  const std::size_t N = globalParticles_;
  const std::size_t M = matterView_.size();
  const PlaceBlocks blocks{N, ranks};
  // Each particle's (place, matter) to the rank whose block of places holds it.
  std::vector<int> sendCounts(static_cast<std::size_t>(ranks), 0), sendOffsets(sendCounts),
      recvCounts(sendCounts), recvOffsets(sendCounts);
  for (std::size_t i = 0; i < n; ++i) {
    sendCounts[static_cast<std::size_t>(blocks.of(static_cast<std::size_t>(serial_[i])))] += 2;
  }
  for (std::size_t q = 1; q < sendCounts.size(); ++q) {
    sendOffsets[q] = sendOffsets[q - 1] + sendCounts[q - 1];
  }
  std::vector<std::int64_t> send(2 * n);
  std::vector<std::size_t> slot(n);  // where particle i's pair went
  std::vector<int> fill = sendOffsets;
  for (std::size_t i = 0; i < n; ++i) {
    const auto q = static_cast<std::size_t>(blocks.of(static_cast<std::size_t>(serial_[i])));
    slot[i] = static_cast<std::size_t>(fill[q]);
    send[slot[i]] = serial_[i];
    send[slot[i] + 1] = cloud_.matter[i];
    fill[q] += 2;
  }
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (std::size_t q = 1; q < recvCounts.size(); ++q) {
    recvOffsets[q] = recvOffsets[q - 1] + recvCounts[q - 1];
  }
  std::vector<std::int64_t> got(static_cast<std::size_t>(recvOffsets.back() + recvCounts.back()));
  MPI_Alltoallv(send.data(), sendCounts.data(), sendOffsets.data(), MPI_INT64_T, got.data(),
                recvCounts.data(), recvOffsets.data(), MPI_INT64_T, MPI_COMM_WORLD);
  // The block's matters in place order; the new place of each: the matters before its own
  // (all ranks), its matter's particles in the blocks before this one, and those before it here.
  const std::size_t lo = blocks.start(comm.rank());
  const std::size_t k = got.size() / 2;
  std::vector<std::int32_t> matterAt(k);
  for (std::size_t q = 0; q < k; ++q) {
    matterAt[static_cast<std::size_t>(got[2 * q]) - lo] = static_cast<std::int32_t>(got[2 * q + 1]);
  }
  std::vector<std::int64_t> count(M, 0), total(M, 0), before(M, 0);
  for (std::int32_t m : matterAt) ++count[static_cast<std::size_t>(m)];
  MPI_Allreduce(count.data(), total.data(), static_cast<int>(M), MPI_INT64_T, MPI_SUM,
                MPI_COMM_WORLD);
  MPI_Exscan(count.data(), before.data(), static_cast<int>(M), MPI_INT64_T, MPI_SUM,
             MPI_COMM_WORLD);
  if (comm.rank() == 0) std::fill(before.begin(), before.end(), 0);
  std::vector<std::int64_t> next(M, 0), placeAt(k);
  for (std::size_t m = 0; m < M; ++m) {
    next[m] = before[m];
    for (std::size_t a = 0; a < m; ++a) next[m] += total[a];
  }
  for (std::size_t q = 0; q < k; ++q) placeAt[q] = next[static_cast<std::size_t>(matterAt[q])]++;
  // The new places back to the senders, in the slots of their pairs.
  for (std::size_t q = 0; q < k; ++q) {
    got[2 * q] = placeAt[static_cast<std::size_t>(got[2 * q]) - lo];
  }
  MPI_Alltoallv(got.data(), recvCounts.data(), recvOffsets.data(), MPI_INT64_T, send.data(),
                sendCounts.data(), sendOffsets.data(), MPI_INT64_T, MPI_COMM_WORLD);
  for (std::size_t i = 0; i < n; ++i) serial_[i] = send[slot[i]];
  // This rank's particles in their new order (grouped by matter).
  std::vector<Index> from(n), to(n);
  for (std::size_t i = 0; i < n; ++i) from[i] = static_cast<Index>(i);
  std::sort(from.begin(), from.end(), [&](Index a, Index b) {
    return serial_[static_cast<std::size_t>(a)] < serial_[static_cast<std::size_t>(b)];
  });
  for (std::size_t q = 0; q < n; ++q) to[static_cast<std::size_t>(from[q])] = static_cast<Index>(q);
  permuteParticles(from);
  if (!updateRanges()) throw std::logic_error("mass transfer left the cloud out of matter order");
  return to;
#else
  return {};
#endif
}

template <int D>
InterfaceGapTracker Simulation<D>::gapTrackerInRows() const {
  InterfaceGapTracker t = interfaceGaps_;
  if (distributed_) t.renumber(rowOfId_);
  return t;
}

template <int D>
std::vector<double> Simulation<D>::initialXInRows() const {
  if (!distributed_) return initialX_;
  std::vector<double> x0(wholeInitialX_.size());
  for (std::size_t i = 0; i < gathered_.size(); ++i) {
    const auto id = static_cast<std::size_t>(gathered_.id[i]);
    for (int d = 0; d < D; ++d) x0[D * i + d] = wholeInitialX_[D * id + d];
  }
  return x0;
}

template <int D>
void Simulation<D>::orderGatheredById() {
  ParticleCloud<D>& g = gathered_;
  const std::size_t n = g.size();
  auto permute = [&](auto* data, std::size_t width) {
    using T = std::remove_reference_t<decltype(*data)>;
    const std::vector<T> old(data, data + width * n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(g.id[i]);
      std::copy(old.begin() + width * i, old.begin() + width * (i + 1), data + width * k);
    }
  };
  permute(g.x(), D);
  permute(g.v(), D);
  permute(g.rho(), 1);
  permute(g.e(), 1);
  permute(g.m.data(), 1);
  permute(g.h.data(), 1);
  permute(g.p.data(), 1);
  permute(g.c.data(), 1);
  permute(g.matter.data(), 1);
  permute(g.region.data(), 1);
  permute(g.id.data(), 1);  // (last: the others read the old ids)
  for (std::size_t i = 0; i < n; ++i) rowOfId_[i] = static_cast<Index>(i);
}

template <int D>
void Simulation<D>::gatherCloud() {
  if (!distributed_) return;
  std::size_t offset = 0;
  collectCloud(gathered_, true, offset);
}

template <int D>
void Simulation<D>::blockCloud() {
  if (!distributed_) return;
  collectCloud(blocked_, false, blockOffset_);
}

template <int D>
void Simulation<D>::collectCloud(ParticleCloud<D>& into, bool toRankZero, std::size_t& offset) {
#ifdef PECM_WITH_MPI
  const Communicator& comm = Communicator::world();
  const std::size_t n = cloud_.size();
  const int ranks = comm.size();
  const std::size_t N = globalParticles_;
  const PlaceBlocks blocks{N, ranks};
  // One row of doubles per particle: serial, x, v, rho (density()), e, p, c, h, m, matter,
  // region, id.
  constexpr std::size_t kRow = 9 + 2 * D;
  std::vector<int> dest(n, 0);
  std::vector<int> sendCounts(static_cast<std::size_t>(ranks), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!toRankZero) dest[i] = blocks.of(static_cast<std::size_t>(serial_[i]));
    sendCounts[static_cast<std::size_t>(dest[i])] += static_cast<int>(kRow);
  }
  std::vector<int> sendOffsets(static_cast<std::size_t>(ranks), 0);
  for (std::size_t q = 1; q < sendOffsets.size(); ++q) {
    sendOffsets[q] = sendOffsets[q - 1] + sendCounts[q - 1];
  }
  std::vector<double> rows(kRow * n);
  std::vector<int> fill = sendOffsets;
  const double* rho = density();
  for (std::size_t i = 0; i < n; ++i) {
    double* r = rows.data() + fill[static_cast<std::size_t>(dest[i])];
    fill[static_cast<std::size_t>(dest[i])] += static_cast<int>(kRow);
    r[0] = static_cast<double>(serial_[i]);
    r[8 + 2 * D] = static_cast<double>(cloud_.id[i]);
    for (int d = 0; d < D; ++d) {
      r[1 + d] = cloud_.x()[D * i + d];
      r[1 + D + d] = cloud_.v()[D * i + d];
    }
    r[1 + 2 * D] = rho[i];
    r[2 + 2 * D] = cloud_.e()[i];
    r[3 + 2 * D] = cloud_.p[i];
    r[4 + 2 * D] = cloud_.c[i];
    r[5 + 2 * D] = cloud_.h[i];
    r[6 + 2 * D] = cloud_.m[i];
    r[7 + 2 * D] = 2.0 * cloud_.matter[i] + cloud_.region[i];
  }
  std::vector<int> recvCounts(static_cast<std::size_t>(ranks), 0),
      recvOffsets(static_cast<std::size_t>(ranks), 0);
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (std::size_t q = 1; q < recvOffsets.size(); ++q) {
    recvOffsets[q] = recvOffsets[q - 1] + recvCounts[q - 1];
  }
  std::vector<double> all(static_cast<std::size_t>(recvOffsets.back() + recvCounts.back()));
  MPI_Alltoallv(rows.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE, all.data(),
                recvCounts.data(), recvOffsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  // The external-energy account: each rank holds its part.
  const double external = cloud_.layout.extra ? *cloud_.layout.external(cloud_.state.data()) : 0.0;
  const double externalSum = comm.sum(external);
  const std::size_t lo = toRankZero ? 0 : blocks.start(comm.rank());
  const std::size_t hi = toRankZero ? (comm.rank() == 0 ? N : 0) : blocks.start(comm.rank() + 1);
  offset = lo;
  const std::size_t k = hi - lo;
  ParticleCloud<D>& g = into;
  g.layout.n = k;
  g.layout.extra = cloud_.layout.extra;
  g.state.assign(g.layout.size(), 0.0);
  for (auto* f : {&g.m, &g.h, &g.p, &g.c}) f->assign(k, 0.0);
  g.matter.assign(k, 0);
  g.region.assign(k, 0);
  g.id.assign(k, 0);
  for (std::size_t q = 0; q < all.size() / kRow; ++q) {
    const double* r = all.data() + kRow * q;
    const auto i = static_cast<std::size_t>(r[0]) - lo;  // in the one-rank order
    g.id[i] = static_cast<std::int64_t>(r[8 + 2 * D]);
    for (int d = 0; d < D; ++d) {
      g.x()[D * i + d] = r[1 + d];
      g.v()[D * i + d] = r[1 + D + d];
    }
    g.rho()[i] = r[1 + 2 * D];
    g.e()[i] = r[2 + 2 * D];
    g.p[i] = r[3 + 2 * D];
    g.c[i] = r[4 + 2 * D];
    g.h[i] = r[5 + 2 * D];
    g.m[i] = r[6 + 2 * D];
    const int code = static_cast<int>(r[7 + 2 * D]);  // 2 matter + region
    g.matter[i] = code / 2;
    g.region[i] = code % 2;
  }
  if (g.layout.extra) *g.layout.external(g.state.data()) = externalSum;
  if (toRankZero && comm.rank() == 0) {
    rowOfId_.assign(N, 0);
    for (std::size_t i = 0; i < N; ++i) rowOfId_[static_cast<std::size_t>(g.id[i])] = Index(i);
  }
#else
  (void)into;
  (void)toRankZero;
  offset = 0;
#endif
}

template <int D>
io::HistoryRow Simulation<D>::historyRow(double t) const {
  const ParticleCloud<D>& c = distributed_ ? blocked_ : cloud_;
  double acc[6] = {};  // mass, momentum (3), kinetic, internal
  Communicator::world().accumulateInRankOrder(acc, 6, [&](double* a) {
    io::HistoryRow part;
    part.mass = a[0];
    part.momentum = {a[1], a[2], a[3]};
    part.kinetic = a[4];
    part.internal = a[5];
    addConservationSums(c, part);
    a[0] = part.mass;
    for (int d = 0; d < 3; ++d) a[1 + d] = part.momentum[static_cast<std::size_t>(d)];
    a[4] = part.kinetic;
    a[5] = part.internal;
  });
  io::HistoryRow r;
  r.time = t;
  r.mass = acc[0];
  r.momentum = {acc[1], acc[2], acc[3]};
  r.kinetic = acc[4];
  r.internal = acc[5];
  r.total = r.kinetic + r.internal;
  if (const double* external = c.layout.external(c.state.data())) r.external = *external;
  return r;
}

template <int D>
double Simulation<D>::wholeMomentumScale() const {
  const ParticleCloud<D>& c = distributed_ ? blocked_ : cloud_;
  double s = 0.0;
  Communicator::world().accumulateInRankOrder(&s, 1, [&](double* a) { *a = momentumScale(c, *a); });
  return s;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
