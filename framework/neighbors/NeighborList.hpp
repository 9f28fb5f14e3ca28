#pragma once
// Neighbour lists from a cell list, with a Verlet skin, for per-point interaction radii
// R_k = kernel support times h_k (a pair interacts when closer than max(R_i, R_j), which covers
// the support of W(r, h_ij) for any mean h_ij of the two). A build lists every pair closer than
// max(E_i, E_j), E_k = (1 + skin) R_k; the lists stay complete while every point's current
// radius plus its own and the largest displacement since the build stays within its E_k, and
// are rebuilt only then (with fixed radii: until some particle has moved more than skin R / 2).
// Each owner's list (the owners are the real particles) holds the indices j != i (real or
// ghost) of its neighbours, sorted. Under on-demand gathering a build lays the cells only, and
// an owner's list is gathered from that build's state when gather() first asks for it: the
// same list a full build gives, for only the owners that need one (under individual time
// steps, the active particles).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "framework/base/Types.hpp"

namespace pecm {

// A point's place in a serial run's order of points: the real particle `id` (the serial
// index when ids are in index order), reached through `chain`, the boundaries whose images
// lead to the point (4 bits each, 1 + the boundary's index, the last image's first, 0 for a
// real particle), and `variant`, which of the images of one source a boundary made (4 bits per
// image, the first image's first). Sorting by (chain, id, variant) is the serial order of
// real particles then ghosts, which are made boundary by boundary from the reals, then the
// earlier ghosts, in order (docs/distributed.md).
struct NeighborOrderKey {
  std::uint32_t chain = 0;
  std::int64_t id = 0;
  std::uint32_t variant = 0;
  friend bool operator<(const NeighborOrderKey& a, const NeighborOrderKey& b) {
    if (a.chain != b.chain) return a.chain < b.chain;
    if (a.id != b.id) return a.id < b.id;
    return a.variant < b.variant;
  }
};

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
  // `largestElsewhere`: the largest displacement of points listed here whose owners another
  // rank holds (a distributed run's remote ghosts move with them).
  bool needsRebuild(std::span<const double> x, std::size_t nOwners, std::span<const double> radius,
                    double growth = 0.0, double largestElsewhere = 0.0) const;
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

  // Owner i's list; it must have been gathered since the last build (always so when not on
  // demand).
  std::span<const Index> neighbors(std::size_t i) const {
    return {neighbors_.data() + start_[i], static_cast<std::size_t>(count_[i])};
  }
  // On demand, build() gathers no list; gather() gathers those of `owners` (any order, no
  // repeats needed) not yet gathered since the build, gatherAll() every owner's. Lists
  // gathered earlier stay valid (their spans may move).
  void setOnDemand(bool onDemand) { onDemand_ = onDemand; }
  void gather(std::span<const Index> owners);
  void gatherAll();
  bool gathered(std::size_t i) const { return ready_[i] != 0; }
  // The entries of the lists gathered since the last build (all owners' when not on demand).
  std::size_t listedPairs() const { return neighbors_.size(); }
  std::size_t ownerCount() const { return owners_; }
  // Lists gathered since the program started (each build's, owner by owner).
  long gatheredLists() const { return gatheredLists_; }
  long buildCount() const { return builds_; }
  // Makes the next needsRebuild true (a restart point: the lists are rebuilt from the state
  // there, as a run restarted there builds them).
  void invalidate() { stale_ = true; }
  // Lists ordered by the points' keys instead of their indices (nullptr: by index); the keys
  // must cover every point of the next build. A distributed run sets them, so that each
  // owner's sums run in the serial run's order whatever the rank holds.
  void setOrderKeys(const std::vector<NeighborOrderKey>* keys) { keys_ = keys; }

 private:
  // True if for some owner k, radius(k) + d_k + d_max > E_k (the lists may be incomplete).
  template <class Radius>
  bool outgrown(std::span<const double> x, std::size_t nOwners, double largestElsewhere,
                Radius&& radius) const;
  // Sets the grid (lo_, dims_, cell_, baseReach_) and sorts the points into its cells.
  void layCells(std::span<const double> x, std::size_t nAll);
  std::size_t cellCoord(std::span<const double> x, std::size_t i, int d) const {
    if (!(cell_ > 0.0)) return 0;
    return std::min(dims_[d] - 1, static_cast<std::size_t>((x[D * i + d] - lo_[d]) / cell_));
  }
  // The cells point k's window reaches: at least baseReach_, and E_k.
  long reachOf(std::size_t k) const;
  // Appends owner i's gathered points (unsorted, without the wide points' scatter) to `list`,
  // from the last build's cells and positions; returns their count.
  std::size_t gatherOwner(std::size_t i, std::vector<Index>& list) const;
  template <class Visit>
  void forCellsAround(std::span<const double> x, std::size_t i, long reach, double own,
                      bool cellsReach, Visit&& visit) const;
  template <class Visit>
  void forCellsAroundWide(std::span<const double> x, std::size_t i, long reach, double own,
                          bool cellsReach, Visit&& visit) const;

  std::size_t owners_ = 0;
  std::vector<Index> start_, count_;  // each owner's list in neighbors_
  std::vector<std::uint8_t> ready_;   // its list gathered since the build
  std::vector<Index> neighbors_;      // the lists, in the order they were gathered
  std::vector<Index> pending_;        // the owners a gather() takes
  bool onDemand_ = false;
  std::size_t gatheredSinceBuild_ = 0;  // the owners whose ready_ is set
  long gatheredLists_ = 0;
  std::vector<double> builtPositions_;  // owners, at the build
  std::vector<double> extended_;        // E_k of every point, at the build
  long builds_ = 0;
  bool stale_ = false;
  const std::vector<NeighborOrderKey>* keys_ = nullptr;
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
  std::vector<Index> scatteredStart_;  // each owner's first entry of scattered_
  std::vector<Index> gathered_;        // the pending owners' gathered counts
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
