#pragma once
// An axis-aligned box [lo, hi] in D <= 3 dimensions (unused axes are [0, 0]).
#include <array>

namespace pecm {

struct Region {
  int dimension = 1;
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  std::array<double, 3> hi{0.0, 0.0, 0.0};

  double length(int axis) const { return hi[axis] - lo[axis]; }
  // True if the interiors intersect.
  bool overlaps(const Region& o) const {
    for (int a = 0; a < dimension; ++a) {
      if (hi[a] <= o.lo[a] || o.hi[a] <= lo[a]) return false;
    }
    return true;
  }
};

}  // namespace pecm
