#pragma once
// The ranks of a run: MPI_COMM_WORLD when the program was built with PECM_WITH_MPI and started
// by mpirun (main initializes MPI then), one rank otherwise. It answers who this process is and
// gives the collective reductions of the run layer's decisions (the stable step is a global
// minimum, a rebuild or a rejection anywhere is one everywhere; docs/distributed.md). On one
// rank every reduction is the identity, so the serial program is the same code.
#include <cstdint>
#include <string>
#include <vector>

#ifdef PECM_WITH_MPI
#include <mpi.h>
#endif

namespace pecm {

class Communicator {
 public:
  // The world of this process (one rank when MPI was not initialized).
  static const Communicator& world() {
    static const Communicator w;
    return w;
  }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  double min(double a) const { return reduce(a, kMin); }
  double max(double a) const { return reduce(a, kMax); }
  double sum(double a) const { return reduce(a, kSum); }
  std::int64_t sum(std::int64_t a) const {
#ifdef PECM_WITH_MPI
    if (distributed()) MPI_Allreduce(MPI_IN_PLACE, &a, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
#endif
    return a;
  }
  bool any(bool a) const {
    int v = a ? 1 : 0;
#ifdef PECM_WITH_MPI
    if (distributed()) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
#endif
    return v != 0;
  }
  // The lowest rank for which `mine` is true (size() if none).
  int first(bool mine) const {
    int r = mine ? rank_ : size_;
#ifdef PECM_WITH_MPI
    if (distributed()) MPI_Allreduce(MPI_IN_PLACE, &r, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
#endif
    return r;
  }
  // Rank `root`'s text on every rank.
  std::string broadcast(std::string text, int root) const {
#ifdef PECM_WITH_MPI
    if (distributed()) {
      long n = static_cast<long>(text.size());
      MPI_Bcast(&n, 1, MPI_LONG, root, MPI_COMM_WORLD);
      text.resize(static_cast<std::size_t>(n));
      MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD);
    }
#else
    (void)root;
#endif
    return text;
  }
  // Rank `root`'s values on every rank.
  std::vector<double> broadcast(std::vector<double> values, int root) const {
#ifdef PECM_WITH_MPI
    if (distributed()) {
      long n = static_cast<long>(values.size());
      MPI_Bcast(&n, 1, MPI_LONG, root, MPI_COMM_WORLD);
      values.resize(static_cast<std::size_t>(n));
      MPI_Bcast(values.data(), static_cast<int>(n), MPI_DOUBLE, root, MPI_COMM_WORLD);
    }
#else
    (void)root;
#endif
    return values;
  }
  // A sequential accumulation in rank order: rank r takes the k accumulators acc as the ranks
  // before it left them, adds its part (add(acc)) and hands them on; every rank gets the last
  // rank's. The same additions in the same order as one rank adding every part in turn, so the
  // sums are the one-rank sums bit for bit (docs/distributed.md, item 8). Collective.
  template <class Add>
  void accumulateInRankOrder(double* acc, int k, Add add) const {
#ifdef PECM_WITH_MPI
    if (distributed()) {
      constexpr int kTag = 7103;
      if (rank_ > 0) {
        MPI_Recv(acc, k, MPI_DOUBLE, rank_ - 1, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      add(acc);
      if (rank_ + 1 < size_) MPI_Send(acc, k, MPI_DOUBLE, rank_ + 1, kTag, MPI_COMM_WORLD);
      MPI_Bcast(acc, k, MPI_DOUBLE, size_ - 1, MPI_COMM_WORLD);
      return;
    }
#else
    (void)k;
#endif
    add(acc);
  }

 private:
  enum Op { kMin, kMax, kSum };
  Communicator() {
#ifdef PECM_WITH_MPI
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (initialized) {
      MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
#endif
  }
  double reduce(double a, Op op) const {
#ifdef PECM_WITH_MPI
    if (distributed()) {
      MPI_Op mpiOp = op == kMin ? MPI_MIN : op == kMax ? MPI_MAX : MPI_SUM;
      MPI_Allreduce(MPI_IN_PLACE, &a, 1, MPI_DOUBLE, mpiOp, MPI_COMM_WORLD);
    }
#else
    (void)op;
#endif
    return a;
  }
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace pecm
