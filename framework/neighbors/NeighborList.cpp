#include "framework/neighbors/NeighborList.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/base/Parallel.hpp"

namespace pecm {

template <int D>
void NeighborList<D>::build(std::span<const double> x, std::size_t nOwners, std::size_t nAll,
                            double range, double skin) {
  uniform_.assign(nAll, range);
  build(x, nOwners, std::span<const double>(uniform_), range > 0.0 ? skin / range : 0.0);
}

template <int D>
void NeighborList<D>::build(std::span<const double> x, std::size_t nOwners,
                            std::span<const double> radius, double skin) {
  const std::size_t nAll = radius.size();
  ++builds_;
  stale_ = false;
  extended_.resize(nAll);
  parallelBlocks(nAll, [&](std::size_t b, std::size_t end) {
    for (std::size_t k = b; k < end; ++k) extended_[k] = (1.0 + skin) * radius[k];
  });
  const double cut = parallelMax(nAll, 0.0, [&](std::size_t k) { return extended_[k]; });

  std::array<double, D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = parallelMin(nAll, kInfinity, [&](std::size_t i) { return x[D * i + d]; });
    hi[d] = parallelMax(nAll, -kInfinity, [&](std::size_t i) { return x[D * i + d]; });
  }
  // Cells as wide as the smallest extended radius, but no narrower than cut / kReach[D - 1]:
  // an owner visits the cells within `reach` cells of its own (reach * cell >= cut), and skips
  // a cell whose box is farther than the larger of its own E_i and the cell's largest E_j.
  // Where radii differ (a density jump, a hot core), a point with a small radius then reads
  // only the cells it can reach, not every point within the largest radius. The cells widen
  // if the box would need far more cells than points (particles that fly far apart must not
  // allocate a huge grid).
  constexpr std::array<double, 3> kReach{8.0, 3.0, 2.0};
  const double smallest = parallelMin(nAll, kInfinity, [&](std::size_t k) { return extended_[k]; });
  double cell = nAll == 0 ? cut : std::max(smallest, cut / kReach[D - 1]);
  std::array<std::size_t, D> dims;
  for (;;) {
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) {
      dims[d] = nAll == 0 ? 1 : static_cast<std::size_t>((hi[d] - lo[d]) / cell) + 1;
      total *= dims[d];
    }
    if (total <= 4 * nAll + 64) break;
    cell *= 2.0;
  }
  std::size_t totalCells = 1;
  for (int d = 0; d < D; ++d) totalCells *= dims[d];
  const long reach = cell > 0.0 ? static_cast<long>(std::ceil(cut / cell - 1e-12)) : 1;

  auto coord = [&](std::size_t i, int d) {
    return std::min(dims[d] - 1, static_cast<std::size_t>((x[D * i + d] - lo[d]) / cell));
  };
  cellOf_.resize(nAll);
  cellStart_.assign(totalCells + 1, 0);
  for (std::size_t i = 0; i < nAll; ++i) {
    std::size_t c = 0;
    for (int d = D - 1; d >= 0; --d) c = c * dims[d] + coord(i, d);
    cellOf_[i] = c;
    ++cellStart_[c + 1];
  }
  cellReach_.assign(totalCells, 0.0);
  for (std::size_t i = 0; i < nAll; ++i) {
    cellReach_[cellOf_[i]] = std::max(cellReach_[cellOf_[i]], extended_[i]);
  }
  for (std::size_t c = 0; c < totalCells; ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(nAll);
  {
    std::vector<Index> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < nAll; ++i) sorted_[fill[cellOf_[i]]++] = static_cast<Index>(i);
  }

  // Owners in chunks of kChunk, handed to threads as they ask, each chunk into its own list
  // (with its owners' counts); the lists are then joined in chunk order, which is owner order:
  // the same lists on any number of threads.
  offsets_.assign(nOwners + 1, 0);
  const std::size_t chunks = (nOwners + kChunk - 1) / kChunk;
  if (chunkLists_.size() < chunks) chunkLists_.resize(chunks);
#pragma omp parallel for schedule(guided, 1)
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    std::vector<Index>& list = chunkLists_[chunk];
    list.clear();
    const std::size_t end = std::min(nOwners, (chunk + 1) * kChunk);
    for (std::size_t i = chunk * kChunk; i < end; ++i) {
      const std::size_t first = list.size();
      std::array<long, D> ci;
      for (int d = 0; d < D; ++d) ci[d] = static_cast<long>(coord(i, d));
      // Visit the (2 reach + 1)^D cells around ci that i or their points reach.
      std::array<long, D> off;
      off.fill(-reach);
      for (;;) {
        bool inside = true;
        std::size_t c = 0;
        double gap2 = 0.0;  // from x_i to the cell's box
        for (int d = D - 1; d >= 0; --d) {
          const long k = ci[d] + off[d];
          if (k < 0 || k >= static_cast<long>(dims[d])) inside = false;
          c = c * dims[d] + static_cast<std::size_t>(std::max(0L, k));
          const double below = lo[d] + static_cast<double>(k) * cell - x[D * i + d];
          const double above = x[D * i + d] - (lo[d] + static_cast<double>(k + 1) * cell);
          const double g = std::max({0.0, below, above});
          gap2 += g * g;
        }
        if (inside) {
          // (1 + 1e-9): a point assigned to a cell by (x - lo) / cell may lie outside the box
          // lo + k cell by round-off.
          const double e = std::max(extended_[i], cellReach_[c]);
          inside = gap2 < e * e * (1.0 + 1e-9);
        }
        if (inside) {
          for (Index s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
            const Index j = sorted_[s];
            if (static_cast<std::size_t>(j) == i) continue;
            double r2 = 0.0;
            for (int d = 0; d < D; ++d) {
              const double dx = x[D * i + d] - x[D * j + d];
              r2 += dx * dx;
            }
            const double e = std::max(extended_[i], extended_[static_cast<std::size_t>(j)]);
            if (r2 < e * e) list.push_back(j);
          }
        }
        int d = 0;
        while (d < D && ++off[d] > reach) off[d++] = -reach;
        if (d == D) break;
      }
      // Sorted lists make the pair order (and so round-off) independent of the cell layout.
      std::sort(list.begin() + static_cast<std::ptrdiff_t>(first), list.end());
      offsets_[i + 1] = static_cast<Index>(list.size() - first);
    }
  }
  for (std::size_t i = 0; i < nOwners; ++i) offsets_[i + 1] += offsets_[i];
  neighbors_.resize(static_cast<std::size_t>(offsets_[nOwners]));
#pragma omp parallel for schedule(static)
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    std::copy(chunkLists_[chunk].begin(), chunkLists_[chunk].end(),
              neighbors_.begin() + offsets_[chunk * kChunk]);
  }
  builtPositions_.resize(D * nOwners);
  parallelBlocks(D * nOwners, [&](std::size_t b, std::size_t end) {
    std::copy(x.begin() + static_cast<std::ptrdiff_t>(b),
              x.begin() + static_cast<std::ptrdiff_t>(end),
              builtPositions_.begin() + static_cast<std::ptrdiff_t>(b));
  });
}

template <int D>
bool NeighborList<D>::needsRebuild(std::span<const double> x, std::size_t nOwners,
                                   double range) const {
  if (stale_ || builds_ == 0 || nOwners != ownerCount()) return true;
  return outgrown(x, nOwners, [&](std::size_t) { return range; });
}

template <int D>
bool NeighborList<D>::needsRebuild(std::span<const double> x, std::size_t nOwners,
                                   std::span<const double> radius, double growth) const {
  if (stale_ || builds_ == 0 || nOwners != ownerCount()) return true;
  const double grown = 1.0 + growth;
  return outgrown(x, nOwners, [&](std::size_t i) { return grown * radius[i]; });
}

// A pair that interacts now, r < max(R_i, R_j) = R_k (k the one of i, j with the larger current
// radius), was closer than R_k + d_i + d_j <= R_k + d_k + d_max at the build: it is listed if
// that is <= E_k. So the lists are complete while R_k + d_k + d_max <= E_k for every owner k
// (a ghost moves with its source and has its radii). A point with a small skin that has not
// moved (a gas at rest ahead of a wave) then allows the others twice the displacement of the
// uniform bound 2 d_max <= min_k (E_k - R_k).
template <int D>
template <class Radius>
bool NeighborList<D>::outgrown(std::span<const double> x, std::size_t nOwners,
                               Radius&& radius) const {
  const double dMax = largestDisplacement(x, nOwners);
  return firstWhere(nOwners, [&](std::size_t k) {
           return radius(k) + displacement(x, k) + dMax > extended_[k];
         }) < nOwners;
}

template <int D>
double NeighborList<D>::largestDisplacement(std::span<const double> x, std::size_t nOwners) const {
  return parallelMax(nOwners, 0.0, [&](std::size_t i) { return displacement(x, i); });
}

template class NeighborList<1>;
template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace pecm
