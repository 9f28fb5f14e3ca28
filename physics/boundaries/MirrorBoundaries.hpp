#pragma once
// Ghost-particle boundaries.
//   "wall":     a reflecting wall at the face: each particle within the interaction range of it
//               (on either side) has a mirror image (position reflected, normal velocity
//               reversed, same rho, e, p), so the wall pushes back with the particle's own
//               pressure, and a particle that crossed it within a step is reflected back at the
//               step's end (specular: |v| and e unchanged). The pairs with images are then
//               mirror-symmetric at every stage, and the wall does no work on the real
//               particles: the missing half of each pair with an image is its mirror pair's
//               present half (docs/decisions.md). Without the reflection a particle whose h is
//               many times its distance to the wall (a hot core at a symmetry plane, where the
//               image's repulsion dW/dr(2d) vanishes as d/h -> 0) drifts through it and loses
//               its image: 2D Sedov's quadrant lost 6 % of its energy at dx = 0.04.
//   "periodic": the axis is periodic with the domain's length L: particles near one face have
//               images shifted by L beyond the other (and by 2L, 3L, ... when the interaction
//               range exceeds L: a narrow strip whose kernels outgrow it, docs/multid.md), and
//               particles leaving the box re-enter.
//   "free":     nothing beyond the face (a free surface, vacuum outside).
#include "framework/module/Boundary.hpp"

namespace pecm {

template <int D>
class WallBoundary final : public Boundary<D> {
 public:
  explicit WallBoundary(const BoundarySetup<D>& setup);
  std::string name() const override { return "wall"; }
  void makeGhosts(const double* x, std::size_t n, double range, GhostSet<D>& ghosts) const override;
  bool reflect(double* x, double* v, std::size_t n) const override;

 private:
  int axis_, side_;
  double face_;
};

template <int D>
class PeriodicBoundary final : public Boundary<D> {
 public:
  explicit PeriodicBoundary(const BoundarySetup<D>& setup);
  std::string name() const override { return "periodic"; }
  void makeGhosts(const double* x, std::size_t n, double range, GhostSet<D>& ghosts) const override;
  bool wrap(double* x, std::size_t n) const override;

 private:
  int axis_;
  double lo_, hi_;
};

template <int D>
class FreeBoundary final : public Boundary<D> {
 public:
  explicit FreeBoundary(const BoundarySetup<D>&) {}
  std::string name() const override { return "free"; }
};

}  // namespace pecm
