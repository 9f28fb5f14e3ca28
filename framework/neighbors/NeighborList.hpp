#pragma once
// Neighbour lists from a cell list, with a Verlet skin, for per-point interaction radii
// R_k = kernel support times h_k (a pair interacts when closer than max(R_i, R_j), which covers
// the support of W(r, h_ij) for any mean h_ij of the two). A build lists every pair closer than
// max(E_i, E_j), E_k = (1 + skin) R_k; the lists stay complete while every point's current
// radius plus its own and the largest displacement since the build stays within its E_k, and
// are rebuilt only then (with fixed radii: until some particle has moved more than skin R / 2).
// Lists are in compressed-row form: for each owner i (the real particles), the indices j != i
// (real or ghost) of its neighbours, sorted.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "framework/base/Types.hpp"

namespace pecm {

template <int D>
class NeighborList {
 public:
  // Builds the lists of owners [0, nOwners) against all points; x is particle-major (x[D*i + d])
  // and `radius` holds the interaction radius of every point (its size is the point count).
  // `skin` is the fraction of each radius added as Verlet skin.
  void build(std::span<const double> x, std::size_t nOwners, std::span<const double> radius,
             double skin);
  // The same with one radius `range` for all nAll points and an absolute skin.
  void build(std::span<const double> x, std::size_t nOwners, std::size_t nAll, double range,
             double skin);

  // True if the lists may be incomplete for the owners' positions x and radii `radius` (which
  // may differ from those built for, as smoothing lengths change).
  // `growth`: a fraction by which the radii may still grow before the next check (a solve of h
  // within a step, GradhDensity), reserved from the skin.
  bool needsRebuild(std::span<const double> x, std::size_t nOwners, std::span<const double> radius,
                    double growth = 0.0) const;
  bool needsRebuild(std::span<const double> x, std::size_t nOwners, double range) const;

  // E_i of owner i at the last build: with d_i owner i's displacement since then
  // (displacement) and d the largest (largestDisplacement), every point closer to i than
  // E_i - d_i - d is in i's list.
  double extendedRadius(std::size_t i) const { return extended_[i]; }
  double displacement(std::span<const double> x, std::size_t i) const {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = x[D * i + d] - builtPositions_[D * i + d];
      r2 += dx * dx;
    }
    return std::sqrt(r2);
  }
  double largestDisplacement(std::span<const double> x, std::size_t nOwners) const;

  std::span<const Index> neighbors(std::size_t i) const {
    return {neighbors_.data() + offsets_[i], neighbors_.data() + offsets_[i + 1]};
  }
  const std::vector<Index>& offsets() const { return offsets_; }
  const std::vector<Index>& flat() const { return neighbors_; }
  std::size_t ownerCount() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  long buildCount() const { return builds_; }
  // Makes the next needsRebuild true (a restart point: the lists are rebuilt from the state
  // there, as a run restarted there builds them).
  void invalidate() { stale_ = true; }

 private:
  // True if for some owner k, radius(k) + d_k + d_max > E_k (the lists may be incomplete).
  template <class Radius>
  bool outgrown(std::span<const double> x, std::size_t nOwners, Radius&& radius) const;
  // Sets the grid (lo_, dims_, cell_, baseReach_) and sorts the points into its cells.
  void layCells(std::span<const double> x, std::size_t nAll);
  std::size_t cellCoord(std::span<const double> x, std::size_t i, int d) const {
    if (!(cell_ > 0.0)) return 0;
    return std::min(dims_[d] - 1, static_cast<std::size_t>((x[D * i + d] - lo_[d]) / cell_));
  }
  // The cells point k's window reaches: at least baseReach_, and E_k.
  long reachOf(std::size_t k) const;
  template <class Visit>
  void forCellsAround(std::span<const double> x, std::size_t i, long reach, double own,
                      bool cellsReach, Visit&& visit) const;
  template <class Visit>
  void forCellsAroundWide(std::span<const double> x, std::size_t i, long reach, double own,
                          bool cellsReach, Visit&& visit) const;

  std::vector<Index> offsets_;
  std::vector<Index> neighbors_;
  std::vector<double> builtPositions_;  // owners, at the build
  std::vector<double> extended_;        // E_k of every point, at the build
  long builds_ = 0;
  bool stale_ = false;
  // Work arrays of the cell list, kept to avoid reallocations.
  std::vector<double> uniform_;
  std::vector<double> quantile_;
  std::vector<std::size_t> cellOf_;
  std::vector<Index> cellStart_;
  std::vector<double> cellReach_;  // the largest extended radius of each cell's points
  std::vector<Index> sorted_;
  std::vector<double> sortedX_, sortedE_;       // positions and E_k in sorted_'s order
  std::vector<std::vector<Index>> chunkLists_;  // the gathered lists of each chunk of owners
  std::vector<Index> wide_;                     // points that scatter (see build)
  std::vector<std::vector<std::pair<Index, Index>>> wideLists_;  // (owner, wide point) of each
  std::vector<std::pair<Index, Index>> scattered_;               // all of them, sorted
  std::vector<Index> gathered_;                                  // owners' gathered counts
  // The grid of the last build.
  std::array<double, D> lo_{}, hi_{};
  std::array<std::size_t, D> dims_{};
  double cell_ = 0.0;
  long baseReach_ = 1;         // the cells every owner's window reaches at least
  std::size_t maxInCell_ = 0;  // the most points in one cell
};

extern template class NeighborList<1>;
extern template class NeighborList<2>;
extern template class NeighborList<3>;

}  // namespace pecm
