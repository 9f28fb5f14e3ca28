#include "physics/boundaries/BufferBoundary.hpp"

#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm {

template <int D>
BufferBoundary<D>::BufferBoundary(const BoundarySetup<D>& setup)
    : axis_(setup.axis),
      side_(setup.side),
      domain_(setup.domain),
      tEnd_(setup.scene.bufferTime),
      safety_(setup.scene.bufferSafety),
      file_(setup.scene.document->file().string()) {}

template <int D>
double BufferBoundary<D>::width(double uIn, double c, double tEnd, double safety, double range,
                                double spacing) {
  const double w = safety * std::max(0.0, uIn + c) * tEnd + 2.0 * range;
  return std::ceil(w / spacing - 1e-9) * spacing;
}

template <int D>
void BufferBoundary<D>::extendRegions(const std::vector<const SubstantialMatter*>& matters,
                                      std::vector<Region>& fill, double spacing,
                                      double range) const {
  const double face = side_ == 0 ? domain_.lo[axis_] : domain_.hi[axis_];
  const double tol = 1e-9 * std::max(1.0, std::abs(face));
  for (std::size_t k = 0; k < matters.size(); ++k) {
    if (matters[k]->startsEmpty()) continue;
    const Region& r = matters[k]->region();
    const double edge = side_ == 0 ? r.lo[axis_] : r.hi[axis_];
    if (std::abs(edge - face) > tol) continue;
    if (matters[k]->radialVelocity()) {
      static const char* axes[3] = {"x", "y", "z"};
      throw InputError(file_ + ": boundary." + axes[axis_] +
                       ": a buffer continues the uniform "
                       "state of matter '" +
                       matters[k]->name() +
                       "', which has a radial "
                       "velocity field; use \"free\" or \"wall\" at this face");
    }
    const double v = matters[k]->initialVelocity()[axis_];
    const double uIn = side_ == 0 ? v : -v;
    // The waves travel at the thermodynamic sound speed, whatever formula the numerics use
    // (Table 2's gamma-law c of ex4's products is 6520 m/s, its waves run at 9221 m/s).
    const Eos& eos = matters[k]->eos();
    const double rho0 = matters[k]->initialDensity(), e0 = matters[k]->initialEnergy();
    const double c = std::max(eos.soundSpeed(rho0, e0),
                              std::sqrt(std::max(0.0, eos.consistentSoundSpeed2(rho0, e0))));
    const double w = width(uIn, c, tEnd_, safety_, range, spacing);
    if (side_ == 0)
      fill[k].lo[axis_] -= w;
    else
      fill[k].hi[axis_] += w;
  }
}

template class BufferBoundary<1>;
template class BufferBoundary<2>;
template class BufferBoundary<3>;

}  // namespace pecm
