#include "physics/boundaries/MirrorBoundaries.hpp"

#include <cmath>

namespace pecm {

namespace {

// Coordinate `axis` of point i among the n real particles and the current ghosts.
template <int D>
double coordinate(const double* x, std::size_t n, const GhostSet<D>& ghosts, std::size_t i,
                  int axis) {
  return i < n ? x[D * i + axis] : ghosts.x()[D * (i - n) + axis];
}

}  // namespace

template <int D>
WallBoundary<D>::WallBoundary(const BoundarySetup<D>& setup)
    : axis_(setup.axis),
      side_(setup.side),
      face_(setup.side == 0 ? setup.domain.lo[setup.axis] : setup.domain.hi[setup.axis]) {}

template <int D>
void WallBoundary<D>::makeGhosts(const double* x, std::size_t n, double range,
                                 GhostSet<D>& ghosts) const {
  const std::size_t count = n + ghosts.size();
  for (std::size_t i = 0; i < count; ++i) {
    // Within range on either side: a particle that crossed the wall during a step keeps its
    // image until the step's end reflects it.
    const double d = coordinate(x, n, ghosts, i, axis_) - face_;
    if (std::abs(d) < range) ghosts.add({static_cast<Index>(i), axis_, -1.0, 2.0 * face_});
  }
}

template <int D>
bool WallBoundary<D>::reflect(double* x, double* v, std::size_t n) const {
  bool moved = false;
  for (std::size_t i = 0; i < n; ++i) {
    double& xa = x[D * i + axis_];
    if (side_ == 0 ? xa < face_ : xa > face_) {
      xa = 2.0 * face_ - xa;
      v[D * i + axis_] = -v[D * i + axis_];
      moved = true;
    }
  }
  return moved;
}

template <int D>
PeriodicBoundary<D>::PeriodicBoundary(const BoundarySetup<D>& setup)
    : axis_(setup.axis), lo_(setup.domain.lo[setup.axis]), hi_(setup.domain.hi[setup.axis]) {}

template <int D>
void PeriodicBoundary<D>::makeGhosts(const double* x, std::size_t n, double range,
                                     GhostSet<D>& ghosts) const {
  const double L = hi_ - lo_;
  const std::size_t count = n + ghosts.size();
  for (std::size_t i = 0; i < count; ++i) {
    const double xa = coordinate(x, n, ghosts, i, axis_);
    // The image shifted by k L lies (xa - lo) + (k - 1) L beyond the face hi (and likewise).
    for (int k = 1; (k - 1) * L < range; ++k) {
      if (xa - lo_ + (k - 1) * L < range) ghosts.add({static_cast<Index>(i), axis_, 1.0, k * L});
      if (hi_ - xa + (k - 1) * L < range) ghosts.add({static_cast<Index>(i), axis_, 1.0, -k * L});
    }
  }
}

template <int D>
bool PeriodicBoundary<D>::wrap(double* x, std::size_t n) const {
  const double L = hi_ - lo_;
  bool moved = false;
  for (std::size_t i = 0; i < n; ++i) {
    double& xa = x[D * i + axis_];
    if (xa < lo_) {
      xa += L;
      moved = true;
    } else if (xa >= hi_) {
      xa -= L;
      moved = true;
    }
  }
  return moved;
}

template class WallBoundary<1>;
template class WallBoundary<2>;
template class WallBoundary<3>;
template class PeriodicBoundary<1>;
template class PeriodicBoundary<2>;
template class PeriodicBoundary<3>;
template class FreeBoundary<1>;
template class FreeBoundary<2>;
template class FreeBoundary<3>;

}  // namespace pecm
