#include "framework/neighbors/NeighborList.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "framework/base/Parallel.hpp"

namespace pecm {

namespace {

// The cells' width is set by this quantile of the extended radii, not by the largest: a hot
// core whose h grew to 6 dx must not widen every cell (3D Sedov: the build took 38 % of the run
// with cells as wide as half the largest radius).
constexpr double kTypicalQuantile = 0.9;
// Round-off margins: a point assigned to a cell by (x - lo) / cell may lie outside the box
// lo + k cell by round-off.
constexpr double kMargin = 1e-9;

}  // namespace

template <int D>
void NeighborList<D>::build(std::span<const double> x, std::size_t nOwners, std::size_t nAll,
                            double range, double skin) {
  uniform_.assign(nAll, range);
  build(x, nOwners, std::span<const double>(uniform_), range > 0.0 ? skin / range : 0.0);
}

template <int D>
void NeighborList<D>::layCells(std::span<const double> x, std::size_t nAll) {
  for (int d = 0; d < D; ++d) {
    lo_[d] = parallelMin(nAll, kInfinity, [&](std::size_t i) { return x[D * i + d]; });
    hi_[d] = parallelMax(nAll, -kInfinity, [&](std::size_t i) { return x[D * i + d]; });
  }
  // Cells a fraction 1 / kReach[D - 1] of the typical extended radius wide (no narrower than
  // the smallest): a typical owner visits the cells within baseReach_ cells of its own, one
  // with a larger radius as many more as it needs, and an owner skips a cell whose box is
  // farther than the larger of its own E_i and the cell's largest E_j. The cells widen if the
  // box would need far more cells than points (particles that fly far apart must not allocate
  // a huge grid).
  constexpr std::array<double, 3> kReach{8.0, 3.0, 2.0};
  double typical = 0.0, smallest = 0.0;
  if (nAll > 0) {
    quantile_.assign(extended_.begin(), extended_.end());
    const auto q = quantile_.begin() +
                   static_cast<std::ptrdiff_t>(kTypicalQuantile * static_cast<double>(nAll - 1));
    std::nth_element(quantile_.begin(), q, quantile_.end());
    typical = *q;
    smallest = *std::min_element(quantile_.begin(), q + 1);
  }
  cell_ = std::max(smallest, typical / kReach[D - 1]);
  for (;;) {
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) {
      dims_[d] =
          nAll == 0 || !(cell_ > 0.0) ? 1 : static_cast<std::size_t>((hi_[d] - lo_[d]) / cell_) + 1;
      total *= dims_[d];
    }
    if (total <= 4 * nAll + 64 || !(cell_ > 0.0)) break;
    cell_ *= 2.0;
  }
  baseReach_ =
      cell_ > 0.0 ? std::max(1L, static_cast<long>(std::ceil(typical / cell_ - 1e-12))) : 1;

  std::size_t totalCells = 1;
  for (int d = 0; d < D; ++d) totalCells *= dims_[d];
  cellOf_.resize(nAll);
  cellStart_.assign(totalCells + 1, 0);
  for (std::size_t i = 0; i < nAll; ++i) {
    std::size_t c = 0;
    for (int d = D - 1; d >= 0; --d) c = c * dims_[d] + cellCoord(x, i, d);
    cellOf_[i] = c;
    ++cellStart_[c + 1];
  }
  cellReach_.assign(totalCells, 0.0);
  for (std::size_t i = 0; i < nAll; ++i) {
    cellReach_[cellOf_[i]] = std::max(cellReach_[cellOf_[i]], extended_[i]);
  }
  maxInCell_ = 0;
  for (std::size_t c = 0; c < totalCells; ++c) {
    maxInCell_ = std::max(maxInCell_, static_cast<std::size_t>(cellStart_[c + 1]));
    cellStart_[c + 1] += cellStart_[c];
  }
  sorted_.resize(nAll);
  std::vector<Index> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < nAll; ++i) sorted_[fill[cellOf_[i]]++] = static_cast<Index>(i);
  // The points' positions and extended radii in cell order, read as streams by the gather.
  sortedX_.resize(D * nAll);
  sortedE_.resize(nAll);
  parallelBlocks(nAll, [&](std::size_t b, std::size_t end) {
    for (std::size_t s = b; s < end; ++s) {
      const auto j = static_cast<std::size_t>(sorted_[s]);
      for (int d = 0; d < D; ++d) sortedX_[D * s + d] = x[D * j + d];
      sortedE_[s] = extended_[j];
    }
  });
}

template <int D>
long NeighborList<D>::reachOf(std::size_t k) const {
  if (!(cell_ > 0.0)) return 1;
  return std::max(baseReach_, static_cast<long>(std::ceil(extended_[k] * (1.0 + kMargin) / cell_)));
}

// Calls visit(c, off) for each grid cell c at offset off (in cells) from point i's cell, within
// `reach` cells of it, whose box is closer to x_i than the larger of `own` and (if
// `cellsReach`) the cell's largest extended radius.
template <int D>
template <class Visit>
[[gnu::always_inline]] inline void NeighborList<D>::forCellsAround(std::span<const double> x,
                                                                   std::size_t i, long reach,
                                                                   double own, bool cellsReach,
                                                                   Visit&& visit) const {
  // Per axis, the window's cells inside the grid and the squared gap from x_i to each; the
  // cells are then visited axis 0 fastest, their gaps summed from the last axis down.
  constexpr long kMaxSpan = 33;
  std::array<long, D> ci, from, to;
  for (int d = 0; d < D; ++d) {
    ci[d] = static_cast<long>(cellCoord(x, i, d));
    from[d] = std::max(-reach, -ci[d]);
    to[d] = std::min(reach, static_cast<long>(dims_[d]) - 1 - ci[d]);
  }
  if (2 * reach + 1 > kMaxSpan) {
    forCellsAroundWide(x, i, reach, own, cellsReach, visit);
    return;
  }
  std::array<std::array<double, kMaxSpan>, D> gap2;
  for (int d = 0; d < D; ++d) {
    for (long o = from[d]; o <= to[d]; ++o) {
      const long k = ci[d] + o;
      const double below = lo_[d] + static_cast<double>(k) * cell_ - x[D * i + d];
      const double above = x[D * i + d] - (lo_[d] + static_cast<double>(k + 1) * cell_);
      const double g = std::max({0.0, below, above});
      gap2[d][static_cast<std::size_t>(o + reach)] = g * g;
    }
  }
  auto at = [&](int d, long o) { return gap2[d][static_cast<std::size_t>(o + reach)]; };
  auto offer = [&](double g, std::size_t c, const std::array<long, D>& off) {
    const double e = cellsReach ? std::max(own, cellReach_[c]) : own;
    if (g < e * e * (1.0 + kMargin)) visit(c, off);
  };
  std::array<long, D> off;
  if constexpr (D == 1) {
    for (off[0] = from[0]; off[0] <= to[0]; ++off[0]) {
      offer(0.0 + at(0, off[0]), static_cast<std::size_t>(ci[0] + off[0]), off);
    }
  } else if constexpr (D == 2) {
    for (off[1] = from[1]; off[1] <= to[1]; ++off[1]) {
      const double g1 = 0.0 + at(1, off[1]);
      const std::size_t c1 = static_cast<std::size_t>(ci[1] + off[1]) * dims_[0];
      for (off[0] = from[0]; off[0] <= to[0]; ++off[0]) {
        offer(g1 + at(0, off[0]), c1 + static_cast<std::size_t>(ci[0] + off[0]), off);
      }
    }
  } else {
    for (off[2] = from[2]; off[2] <= to[2]; ++off[2]) {
      const double g2 = 0.0 + at(2, off[2]);
      const std::size_t c2 = static_cast<std::size_t>(ci[2] + off[2]) * dims_[1];
      for (off[1] = from[1]; off[1] <= to[1]; ++off[1]) {
        const double g1 = g2 + at(1, off[1]);
        const std::size_t c1 = (c2 + static_cast<std::size_t>(ci[1] + off[1])) * dims_[0];
        for (off[0] = from[0]; off[0] <= to[0]; ++off[0]) {
          offer(g1 + at(0, off[0]), c1 + static_cast<std::size_t>(ci[0] + off[0]), off);
        }
      }
    }
  }
}

// forCellsAround for windows wider than its tables (a point whose radius spans many cells).
template <int D>
template <class Visit>
void NeighborList<D>::forCellsAroundWide(std::span<const double> x, std::size_t i, long reach,
                                         double own, bool cellsReach, Visit&& visit) const {
  std::array<long, D> ci;
  for (int d = 0; d < D; ++d) ci[d] = static_cast<long>(cellCoord(x, i, d));
  std::array<long, D> off;
  off.fill(-reach);
  for (;;) {
    bool inside = true;
    std::size_t c = 0;
    double gap2 = 0.0;  // from x_i to the cell's box
    for (int d = D - 1; d >= 0; --d) {
      const long k = ci[d] + off[d];
      if (k < 0 || k >= static_cast<long>(dims_[d])) inside = false;
      c = c * dims_[d] + static_cast<std::size_t>(std::max(0L, k));
      const double below = lo_[d] + static_cast<double>(k) * cell_ - x[D * i + d];
      const double above = x[D * i + d] - (lo_[d] + static_cast<double>(k + 1) * cell_);
      const double g = std::max({0.0, below, above});
      gap2 += g * g;
    }
    if (inside) {
      const double e = cellsReach ? std::max(own, cellReach_[c]) : own;
      if (gap2 < e * e * (1.0 + kMargin)) visit(c, off);
    }
    int d = 0;
    while (d < D && ++off[d] > reach) off[d++] = -reach;
    if (d == D) break;
  }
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
  layCells(x, nAll);
  builtPositions_.resize(D * nOwners);
  parallelBlocks(D * nOwners, [&](std::size_t b, std::size_t end) {
    std::copy(x.begin() + static_cast<std::ptrdiff_t>(b),
              x.begin() + static_cast<std::ptrdiff_t>(end),
              builtPositions_.begin() + static_cast<std::ptrdiff_t>(b));
  });
  auto close = [&](std::size_t i, std::size_t j) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = x[D * i + d] - x[D * j + d];
      r2 += dx * dx;
    }
    const double e = std::max(extended_[i], extended_[j]);
    return r2 < e * e;
  };

  // The gather (gatherOwner) lists for owner i the points of the cells within reachOf(i) of
  // its own that are closer than max(E_i, E_j). That window holds every point within
  // baseReach_ cells of x_i, so it misses a pair only if E_j exceeds baseReach_ cells: those
  // "wide" points scatter here, each adding itself to the list of each owner i that it
  // reaches and whose window does not hold w's cell (an offset beyond reachOf(i) in some axis).
  wide_.clear();
  for (std::size_t k = 0; k < nAll; ++k) {
    if (cell_ > 0.0 && extended_[k] * (1.0 + kMargin) > static_cast<double>(baseReach_) * cell_) {
      wide_.push_back(static_cast<Index>(k));
    }
  }
  if (wideLists_.size() < wide_.size()) wideLists_.resize(wide_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < wide_.size(); ++b) {
    const auto w = static_cast<std::size_t>(wide_[b]);
    std::vector<std::pair<Index, Index>>& pairs = wideLists_[b];
    pairs.clear();
    forCellsAround(x, w, reachOf(w), extended_[w], false, [&](std::size_t c, const auto& off) {
      long far = 0;
      for (int d = 0; d < D; ++d) far = std::max(far, std::abs(off[d]));
      if (far <= baseReach_) return;  // within every owner's window
      for (Index s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
        const auto i = static_cast<std::size_t>(sorted_[s]);
        if (i < nOwners && i != w && far > reachOf(i) && close(i, w)) {
          pairs.emplace_back(static_cast<Index>(i), static_cast<Index>(w));
        }
      }
    });
  }
  scattered_.clear();
  for (std::size_t b = 0; b < wide_.size(); ++b) {
    scattered_.insert(scattered_.end(), wideLists_[b].begin(), wideLists_[b].end());
  }
  std::sort(scattered_.begin(), scattered_.end());
  scatteredStart_.assign(nOwners + 1, 0);
  for (const auto& [i, w] : scattered_) ++scatteredStart_[static_cast<std::size_t>(i) + 1];
  for (std::size_t i = 0; i < nOwners; ++i) scatteredStart_[i + 1] += scatteredStart_[i];

  owners_ = nOwners;
  start_.assign(nOwners, 0);
  count_.assign(nOwners, 0);
  ready_.assign(nOwners, 0);
  gatheredSinceBuild_ = 0;
  neighbors_.clear();
  if (!onDemand_) gatherAll();
}

template <int D>
[[gnu::flatten]] std::size_t NeighborList<D>::gatherOwner(std::size_t i,
                                                          std::vector<Index>& list) const {
  const std::size_t first = list.size();
  const std::span<const double> x(builtPositions_);
  std::array<double, D> xi;
  for (int d = 0; d < D; ++d) xi[d] = x[D * i + d];
  const double ei = extended_[i];
  const long reach = reachOf(i);
  // Room for every point of the window, reserved once per owner.
  std::size_t window = maxInCell_;
  for (int d = 0; d < D; ++d) window *= static_cast<std::size_t>(2 * reach + 1);
  list.resize(first + window);
  Index* out = list.data();
  std::size_t k = first;
  forCellsAround(x, i, reach, ei, true, [&](std::size_t c, const auto&) {
    // Branch-free: every candidate is written, the count advances for those in reach (a
    // branch on r < E is taken about half the time and mispredicted as often).
    const auto begin = static_cast<std::size_t>(cellStart_[c]);
    const auto count = static_cast<std::size_t>(cellStart_[c + 1]) - begin;
    const double* xs = sortedX_.data() + D * begin;
    const double* es = sortedE_.data() + begin;
    const Index* js = sorted_.data() + begin;
    for (std::size_t s = 0; s < count; ++s) {
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        const double dx = xi[d] - xs[D * s + d];
        r2 += dx * dx;
      }
      const double e = std::max(ei, es[s]);
      out[k] = js[s];
      k += static_cast<std::size_t>((r2 < e * e) & (static_cast<std::size_t>(js[s]) != i));
    }
  });
  list.resize(k);
  // Sorted lists make the pair order (and so round-off) independent of the cell layout.
  std::sort(list.begin() + static_cast<std::ptrdiff_t>(first), list.end());
  return k - first;
}

template <int D>
void NeighborList<D>::gatherAll() {
  if (gatheredSinceBuild_ == owners_) return;
  pending_.resize(owners_);
  for (std::size_t i = 0; i < owners_; ++i) pending_[i] = static_cast<Index>(i);
  gather(pending_);
}

// The pending owners in chunks of kChunk, handed to threads as they ask, each chunk into its
// own list (with its owners' counts); each owner's gathered and scattered points are then
// merged in index order into neighbors_, in the pending order: the same lists on any number
// of threads.
template <int D>
void NeighborList<D>::gather(std::span<const Index> owners) {
  if (owners.data() != pending_.data()) pending_.assign(owners.begin(), owners.end());
  // The owners not gathered since the build, each once.
  std::size_t np = 0;
  for (Index i : pending_) {
    auto& ready = ready_[static_cast<std::size_t>(i)];
    if (!ready) pending_[np++] = i;
    ready = 1;
  }
  pending_.resize(np);
  if (np == 0) return;
  gatheredLists_ += static_cast<long>(np);
  gatheredSinceBuild_ += np;
  const std::size_t chunks = (np + kChunk - 1) / kChunk;
  if (chunkLists_.size() < chunks) chunkLists_.resize(chunks);
  gathered_.resize(np);
#pragma omp parallel for schedule(guided, 1) if (chunks > 1)
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    std::vector<Index>& list = chunkLists_[chunk];
    list.clear();
    const std::size_t end = std::min(np, (chunk + 1) * kChunk);
    for (std::size_t p = chunk * kChunk; p < end; ++p) {
      gathered_[p] = static_cast<Index>(gatherOwner(static_cast<std::size_t>(pending_[p]), list));
    }
  }
  std::size_t at = neighbors_.size();
  for (std::size_t p = 0; p < np; ++p) {
    const auto i = static_cast<std::size_t>(pending_[p]);
    start_[i] = static_cast<Index>(at);
    count_[i] = gathered_[p] + (scatteredStart_[i + 1] - scatteredStart_[i]);
    at += static_cast<std::size_t>(count_[i]);
  }
  neighbors_.resize(at);
#pragma omp parallel for schedule(static) if (chunks > 1)
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    const Index* g = chunkLists_[chunk].data();
    const std::size_t end = std::min(np, (chunk + 1) * kChunk);
    for (std::size_t p = chunk * kChunk; p < end; ++p) {
      const auto i = static_cast<std::size_t>(pending_[p]);
      const Index* gEnd = g + gathered_[p];
      Index* out = neighbors_.data() + start_[i];
      auto sc = scattered_.begin() + scatteredStart_[i];
      const auto scEnd = scattered_.begin() + scatteredStart_[i + 1];
      for (; sc != scEnd; ++sc) {
        while (g != gEnd && *g < sc->second) *out++ = *g++;
        *out++ = sc->second;
      }
      out = std::copy(g, gEnd, out);
      g = gEnd;
      if (keys_) {
        const auto& key = *keys_;
        std::sort(neighbors_.data() + start_[i], out, [&](Index a, Index b) {
          return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
        });
      }
    }
  }
}

template <int D>
bool NeighborList<D>::needsRebuild(std::span<const double> x, std::size_t nOwners,
                                   double range) const {
  if (stale_ || builds_ == 0 || nOwners != ownerCount()) return true;
  return outgrown(x, nOwners, 0.0, [&](std::size_t) { return range; });
}

template <int D>
bool NeighborList<D>::needsRebuild(std::span<const double> x, std::size_t nOwners,
                                   std::span<const double> radius, double growth,
                                   double largestElsewhere) const {
  if (stale_ || builds_ == 0 || nOwners != ownerCount()) return true;
  const double grown = 1.0 + growth;
  return outgrown(x, nOwners, largestElsewhere, [&](std::size_t i) { return grown * radius[i]; });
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
                               double largestElsewhere, Radius&& radius) const {
  const double dMax = std::max(largestElsewhere, largestDisplacement(x, nOwners));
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
