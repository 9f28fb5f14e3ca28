#pragma once
// The partition of a distributed run's particles among the ranks: Zoltan's recursive
// coordinate bisection (RCB) of their positions, with KEEP_CUTS, so that point assignment
// names the rank whose part holds any position (docs/distributed.md). Built once from the
// whole cloud that every rank constructs from the scene (the same on all), each rank then keeps
// the particles of its part. On one rank (or without PECM_WITH_MPI) every point is rank 0's.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pecm {

class Decomposition {
 public:
  // Partitions the n points x (particle-major, dimension D) that every rank holds alike; each
  // rank hands Zoltan the block [rank n / R, (rank + 1) n / R) and every rank then assigns
  // all n. Collective.
  Decomposition(const double* x, std::size_t n, int dimension);
  // Partitions the particles of a running cloud: each rank hands Zoltan its own n points x, with
  // their places in the one-rank cloud (the global ids) and work weights; owners() is then
  // empty and owner() names the rank of any position. Collective.
  Decomposition(const double* x, const std::int64_t* place, const double* weight, std::size_t n,
                int dimension);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  // The owning rank of each of the n points given to the constructor.
  const std::vector<int>& owners() const { return owners_; }
  // The rank whose part holds position p (D coordinates).
  int owner(const double* p) const;

 private:
  struct Input;
  void partition(const Input& in);
  int dimension_;
  std::vector<int> owners_;
  void* zoltan_ = nullptr;  // struct Zoltan_Struct*
};

}  // namespace pecm
