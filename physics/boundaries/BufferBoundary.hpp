#pragma once
// Boundary "buffer": the matter at a face is continued beyond it by a buffer of particles in the
// same state, wide enough that no disturbance from the buffer's free outer end reaches the
// scene's domain by t_end. A disturbance from the outer end travels into the buffer at
// c + u_in (u_in the velocity component pointing into the domain), so the width is
//   W = safety * max(0, u_in + c) * t_end + 2 kappa h,
// rounded up to whole particle spacings (kappa h: the kernel's support radius; safety is
// boundary.buffer_safety, 1.25 by default).
#include "framework/module/Boundary.hpp"

namespace pecm {

template <int D>
class BufferBoundary final : public Boundary<D> {
 public:
  explicit BufferBoundary(const BoundarySetup<D>& setup);
  std::string name() const override { return "buffer"; }
  void extendRegions(const std::vector<const SubstantialMatter*>& matters,
                     std::vector<Region>& fill, double spacing, double range) const override;

  // The buffer width for a matter state (exposed for tests and documentation).
  static double width(double uIn, double c, double tEnd, double safety, double range,
                      double spacing);

 private:
  int axis_, side_;
  Region domain_;
  double tEnd_, safety_;
  std::string file_;
};

}  // namespace pecm
