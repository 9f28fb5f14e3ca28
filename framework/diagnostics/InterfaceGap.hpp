#pragma once
// The interface gap of a multi-material run in 2D and 3D, the analogue of the 1D gap
// (ErrorMetrics.hpp) along a whole interface. The interface particles are those whose nearest
// particle of another matter is, at t = 0, within 1.25 lattice spacings (the face neighbours
// across the interface on a lattice; not the diagonal ones at sqrt(2)). At each output, each
// interface particle i has the gap
//   g_i = |x_i - x_j| / ((V_i^(1/D) + V_j^(1/D)) / 2),   j its nearest particle of another matter,
// V = m / rho: 1 on the initial lattice, > 1 where the materials separate (the paper's Fig. 2:
// SPH splits the interface), < 1 where they interpenetrate. The tracker reports the largest and
// the mean g over the interface particles, the set fixed at t = 0 (Lagrangian, like overheat).
// The nearest particle comes from a neighbour list of the interface particles within
// kSearchSpacings initial spacings (a scan of every particle for the wider gaps).
#include <cstdint>
#include <vector>

#include "framework/base/Types.hpp"
#include "framework/io/OutputTypes.hpp"

namespace pecm {

class InterfaceGapTracker {
 public:
  InterfaceGapTracker() = default;
  // The interface particles of the n particles at x (D per particle), by matter id.
  InterfaceGapTracker(const double* x, const std::int32_t* matter, std::size_t n, int D,
                      double spacing);

  bool empty() const { return set_.empty(); }
  std::size_t size() const { return set_.size(); }
  struct Gap {
    double max = 0.0;
    double mean = 0.0;
    Index worst = -1;  // the particle of the largest gap
  };
  Gap measure(const io::SnapshotView& s) const;
  // After the cloud was reordered (a mass transfer): particle i is now particle to[i].
  void renumber(const std::vector<Index>& to) {
    for (Index& i : set_) i = to[static_cast<std::size_t>(i)];
  }
  static constexpr double kSearchSpacings = 4.0;

 private:
  int dimension_ = 1;
  double spacing_ = 0.0;
  std::vector<Index> set_;
};

}  // namespace pecm
