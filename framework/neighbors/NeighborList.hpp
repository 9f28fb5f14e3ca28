#pragma once
// Neighbour lists from a cell list, with a Verlet skin: lists hold every pair closer than
// cutoff + skin, so they stay complete until some particle has moved more than skin / 2 and are
// rebuilt only then. Lists are in compressed-row form: for each owner i (the real particles),
// the indices j != i (real or ghost) of its neighbours.
#include <cstddef>
#include <span>
#include <vector>

#include "framework/core/Types.hpp"

namespace pecm {

template <int D>
class NeighborList {
 public:
  // Builds the lists of owners [0, nOwners) against all points; x is particle-major (x[D*i + d])
  // and holds nAll points. `range` is the interaction range (kernel support times h).
  void build(std::span<const double> x, std::size_t nOwners, std::size_t nAll, double range,
             double skin);

  // True if the lists may be incomplete for positions x of the owners (a particle moved more
  // than skin / 2 since the build), or if `range` grew beyond the range built for.
  bool needsRebuild(std::span<const double> x, std::size_t nOwners, double range) const;

  std::span<const Index> neighbors(std::size_t i) const {
    return {neighbors_.data() + offsets_[i], neighbors_.data() + offsets_[i + 1]};
  }
  const std::vector<Index>& offsets() const { return offsets_; }
  const std::vector<Index>& flat() const { return neighbors_; }
  std::size_t ownerCount() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  long buildCount() const { return builds_; }
  double listRange() const { return range_ + skin_; }

 private:
  std::vector<Index> offsets_;
  std::vector<Index> neighbors_;
  std::vector<double> builtPositions_;
  double range_ = 0.0;
  double skin_ = 0.0;
  long builds_ = 0;
  // Work arrays of the cell list, kept to avoid reallocations.
  std::vector<std::size_t> cellOf_;
  std::vector<Index> cellStart_;
  std::vector<Index> sorted_;
};

extern template class NeighborList<1>;
extern template class NeighborList<2>;
extern template class NeighborList<3>;

}  // namespace pecm
