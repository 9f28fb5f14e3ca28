#include "framework/run/HaloExchange.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <limits>

#include "framework/base/Communicator.hpp"

namespace pecm {

namespace {
#ifdef PECM_WITH_MPI
constexpr int kFillTag = 7101;  // an exchange's data
constexpr int kFailTag = 7102;  // the answer of a rank that failed

// Waits for an exchange's messages (the first `receives` requests are its receives) and adds
// the time since `start` to `seconds`; a neighbour that had failed answered with kFailTag.
void awaitExchange(std::vector<MPI_Request>& requests, std::vector<MPI_Status>& statuses,
                   std::size_t receives, std::chrono::steady_clock::time_point start,
                   double& seconds) {
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), statuses.data());
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t k = 0; k < receives; ++k) {
    if (statuses[k].MPI_TAG == kFailTag) throw RemoteFailure();
  }
}
#endif
}  // namespace

void HaloExchange::select(const double* x, std::size_t n, int dimension, const double* reach,
                          const double* period, const std::int64_t* id) {
  neighbours_.clear();
  sendIndex_.clear();
  received_ = 0;
  remoteIds_.clear();
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) return;
#ifdef PECM_WITH_MPI
  const int ranks = comm.size();
  const auto D = static_cast<std::size_t>(dimension);
  // Every rank's bounding box of its points (lo, hi) and of their reaches (the union of the
  // boxes x_i +- E_i).
  constexpr std::size_t kBox = 12;
  std::vector<double> boxes(kBox * static_cast<std::size_t>(ranks));
  std::array<double, kBox> mine{};
  for (std::size_t d = 0; d < 3; ++d) {
    mine[d] = mine[6 + d] = std::numeric_limits<double>::infinity();
    mine[3 + d] = mine[9 + d] = -std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < D; ++d) {
      const double p = x[D * i + d];
      mine[d] = std::min(mine[d], p);
      mine[3 + d] = std::max(mine[3 + d], p);
      mine[6 + d] = std::min(mine[6 + d], p - reach[i]);
      mine[9 + d] = std::max(mine[9 + d], p + reach[i]);
    }
  }
  MPI_Allgather(mine.data(), kBox, MPI_DOUBLE, boxes.data(), kBox, MPI_DOUBLE, MPI_COMM_WORLD);
  // The shifts by whole periods (0 or +-L on each periodic axis).
  std::vector<std::array<double, 3>> shifts{{0.0, 0.0, 0.0}};
  for (std::size_t d = 0; d < D; ++d) {
    if (!(period[d] > 0.0)) continue;
    const std::size_t m = shifts.size();
    for (std::size_t k = 0; k < m; ++k) {
      for (double s : {-period[d], period[d]}) {
        auto shifted = shifts[k];
        shifted[d] = s;
        shifts.push_back(shifted);
      }
    }
  }
  std::vector<int> sendCounts(static_cast<std::size_t>(ranks), 0);
  std::vector<std::vector<std::size_t>> lists(static_cast<std::size_t>(ranks));
  for (int q = 0; q < ranks; ++q) {
    if (q == comm.rank()) continue;
    const double* box = boxes.data() + kBox * static_cast<std::size_t>(q);
    if (!(box[0] <= box[3])) continue;  // no points there
    for (std::size_t i = 0; i < n; ++i) {
      for (const auto& s : shifts) {
        // Within q's reaches, or q's points within this one's: max(E_i, E_j) covers the pair.
        bool inReach = true, inOwn = true;
        for (std::size_t d = 0; d < D; ++d) {
          const double p = x[D * i + d] + s[d];
          inReach &= p >= box[6 + d] && p <= box[9 + d];
          inOwn &= p >= box[d] - reach[i] && p <= box[3 + d] + reach[i];
        }
        const bool inside = inReach || inOwn;
        if (inside) {
          lists[static_cast<std::size_t>(q)].push_back(i);
          break;
        }
      }
    }
    sendCounts[static_cast<std::size_t>(q)] =
        static_cast<int>(lists[static_cast<std::size_t>(q)].size());
  }
  std::vector<int> recvCounts(static_cast<std::size_t>(ranks), 0);
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  // A neighbour either way exchanges both ways (possibly nothing), so that every exchange has
  // one message each way per neighbour, which settle() relies on.
  for (int q = 0; q < ranks; ++q) {
    const auto k = static_cast<std::size_t>(q);
    if (sendCounts[k] == 0 && recvCounts[k] == 0) continue;
    Neighbour nb{q, sendIndex_.size(), lists[k].size(), received_,
                 static_cast<std::size_t>(recvCounts[k])};
    sendIndex_.insert(sendIndex_.end(), lists[k].begin(), lists[k].end());
    received_ += nb.recvCount;
    neighbours_.push_back(nb);
  }
  std::vector<std::int64_t> ids(n + received_);
  std::copy(id, id + n, ids.begin());
  fill(ids.data(), sizeof(std::int64_t), n);
  remoteIds_.assign(ids.begin() + static_cast<std::ptrdiff_t>(n), ids.end());
#else
  (void)x, (void)n, (void)dimension, (void)reach, (void)period, (void)id;
#endif
}

void HaloExchange::fill(void* a, std::size_t bytes, std::size_t n) const {
#ifdef PECM_WITH_MPI
  ++exchanges_;
  if (neighbours_.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  bytesSent_ += static_cast<double>(sendIndex_.size() * bytes);
  char* base = static_cast<char*>(a);
  sendBuffer_.resize(sendIndex_.size() * bytes);
  for (std::size_t k = 0; k < sendIndex_.size(); ++k) {
    std::memcpy(sendBuffer_.data() + k * bytes, base + sendIndex_[k] * bytes, bytes);
  }
  std::vector<MPI_Request>& requests = requests_;
  std::vector<MPI_Status>& statuses = statuses_;
  requests.resize(2 * neighbours_.size());
  statuses.resize(requests.size());
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& nb = neighbours_[k];
    MPI_Irecv(base + (n + nb.recvBegin) * bytes, static_cast<int>(nb.recvCount * bytes), MPI_BYTE,
              nb.rank, MPI_ANY_TAG, MPI_COMM_WORLD, &requests[k]);
  }
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& nb = neighbours_[k];
    MPI_Isend(sendBuffer_.data() + nb.sendBegin * bytes, static_cast<int>(nb.sendCount * bytes),
              MPI_BYTE, nb.rank, kFillTag, MPI_COMM_WORLD, &requests[neighbours_.size() + k]);
  }
  awaitExchange(requests, statuses, neighbours_.size(), start, exchangeSeconds_);
#else
  (void)a, (void)bytes, (void)n;
#endif
}

void HaloExchange::returnToOwners(const void* a, std::size_t bytes, std::size_t n,
                                  std::vector<char>& received) const {
  received.resize(sendIndex_.size() * bytes);
#ifdef PECM_WITH_MPI
  ++exchanges_;
  if (neighbours_.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  bytesSent_ += static_cast<double>(received_ * bytes);
  const char* base = static_cast<const char*>(a);
  std::vector<MPI_Request>& requests = requests_;
  std::vector<MPI_Status>& statuses = statuses_;
  requests.resize(2 * neighbours_.size());
  statuses.resize(requests.size());
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& nb = neighbours_[k];
    MPI_Irecv(received.data() + nb.sendBegin * bytes, static_cast<int>(nb.sendCount * bytes),
              MPI_BYTE, nb.rank, MPI_ANY_TAG, MPI_COMM_WORLD, &requests[k]);
  }
  for (std::size_t k = 0; k < neighbours_.size(); ++k) {
    const Neighbour& nb = neighbours_[k];
    MPI_Isend(base + (n + nb.recvBegin) * bytes, static_cast<int>(nb.recvCount * bytes), MPI_BYTE,
              nb.rank, kFillTag, MPI_COMM_WORLD, &requests[neighbours_.size() + k]);
  }
  awaitExchange(requests, statuses, neighbours_.size(), start, exchangeSeconds_);
#else
  (void)a, (void)n;
#endif
}

namespace {
double gSettleSeconds = 0.0;
}  // namespace

double HaloExchange::settleSeconds() {
  return gSettleSeconds;
}

void HaloExchange::settle() {
#ifdef PECM_WITH_MPI
  if (!Communicator::world().distributed()) return;
  const auto start = std::chrono::steady_clock::now();
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  std::vector<char> scratch;
  for (int done = 0; !done;) {
    for (int tag : {kFillTag, kFailTag}) {
      int pending = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &pending, &status);
      if (!pending) continue;
      int size = 0;
      MPI_Get_count(&status, MPI_BYTE, &size);
      scratch.resize(static_cast<std::size_t>(std::max(size, 1)));
      MPI_Recv(scratch.data(), size, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      // An exchange addressed to a rank that has left its section: answer that it failed.
      if (tag == kFillTag) {
        MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kFailTag, MPI_COMM_WORLD);
      }
    }
    MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
  }
  gSettleSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
#endif
}

}  // namespace pecm
