#pragma once
// Thread-parallel loops over particles (OpenMP, built with PECM_WITH_OPENMP; serial without).
// Every loop of the framework and the methods owns its particle: iteration i writes only i's
// outputs and reads the others', so no two threads write the same place and each particle's
// sums run in its neighbour order whatever the thread count. Results are therefore the same,
// bit for bit, on any number of threads. Particles go out by OpenMP's guided schedule: large
// contiguous ranges first, then chunks down to kChunk as threads ask for them (the cost per
// particle varies: compressed gas, ghosts near walls). Step limits are reduced per thread and
// merged by the smallest limit, ties to the lowest particle index: the particle the serial loop
// names. Loops of uniform cost (copies, fills, the integrator's vector operations) go out in fixed
// blocks of kBlock; sums over them add one partial per block, in block order, so that they too
// are the same on any thread count. Minima, maxima and first indices are exact in any order.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "framework/base/StepLimit.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pecm {

// Threads the loops use: --threads N, else OMP_NUM_THREADS, else the cores (1 without OpenMP).
inline int threadCount() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

inline void setThreadCount(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

inline constexpr std::size_t kChunk = 128;
inline constexpr std::size_t kBlock = 4096;

// body(i) for i in [0, n).
template <class Body>
void parallelFor(std::size_t n, Body&& body) {
#pragma omp parallel for schedule(guided, kChunk)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

// body(i, limit) for i in [0, n), each thread offering to its own limit; the merged limit.
template <class Body>
StepLimit parallelForLimit(std::size_t n, Body&& body) {
#ifdef _OPENMP
  std::vector<StepLimit> limits(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    StepLimit local;
#pragma omp for schedule(guided, kChunk)
    for (std::size_t i = 0; i < n; ++i) body(i, local);
    limits[static_cast<std::size_t>(omp_get_thread_num())] = local;
  }
  StepLimit merged;
  for (const StepLimit& l : limits) {
    if (l.dt < merged.dt || (l.dt == merged.dt && l.particle >= 0 &&
                             (merged.particle < 0 || l.particle < merged.particle))) {
      merged = l;
    }
  }
  return merged;
#else
  StepLimit limit;
  for (std::size_t i = 0; i < n; ++i) body(i, limit);
  return limit;
#endif
}

// body(begin, end) over the blocks [b kBlock, min(n, (b + 1) kBlock)); serial for one block.
template <class Body>
void parallelBlocks(std::size_t n, Body&& body) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) if (blocks > 1)
  for (std::size_t b = 0; b < blocks; ++b) body(b * kBlock, std::min(n, (b + 1) * kBlock));
}

// sum over i in [0, n) of term(i): left to right within each block, then the blocks' partials
// left to right (one block: the serial sum).
template <class Term>
double blockedSum(std::size_t n, Term&& term) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  if (blocks <= 1) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += term(i);
    return sum;
  }
  thread_local std::vector<double> partial;
  partial.assign(blocks, 0.0);
  double* out = partial.data();
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    double sum = 0.0;
    for (std::size_t i = b * kBlock, end = std::min(n, (b + 1) * kBlock); i < end; ++i) {
      sum += term(i);
    }
    out[b] = sum;
  }
  double sum = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) sum += out[b];
  return sum;
}

// max over i in [0, n) of value(i), and `lowest` for n = 0 (NaN values are skipped).
template <class Value>
double parallelMax(std::size_t n, double lowest, Value&& value) {
  double m = lowest;
#pragma omp parallel for schedule(static) reduction(max : m) if (n > kBlock)
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, value(i));
  return m;
}

// min over i of value(i), and `highest` for n = 0: -max(-value), exactly.
template <class Value>
double parallelMin(std::size_t n, double highest, Value&& value) {
  return -parallelMax(n, -highest, [&](std::size_t i) { return -value(i); });
}

// The lowest i in [0, n) with pred(i), or n: the particle a serial scan would stop at.
template <class Pred>
std::size_t firstWhere(std::size_t n, Pred&& pred) {
  std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) if (n > kBlock)
  for (std::size_t i = 0; i < n; ++i) {
    if (i < first && pred(i)) first = i;
  }
  return first;
}

}  // namespace pecm
