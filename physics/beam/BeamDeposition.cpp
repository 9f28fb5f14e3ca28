#include "physics/beam/BeamDeposition.hpp"

#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "materials/RayBeam.hpp"
#include "physics/common/MatterTable.hpp"

namespace pecm {

template <int D>
BeamDeposition<D>::BeamDeposition(const RunSetup<D>& setup)
    : beam_(dynamic_cast<const RayBeam*>(setup.source)), width_(setup.dx) {
  if (!beam_) {
    throw InputError(
        "module 'beam-deposition' acts for a matter of class \"ray-beam\"; add one "
        "as a [[matter]] table instead of naming the module");
  }
  kappa_ = perMatter(beam_->node(), "absorption", setup.matters);
  // Unit vectors across the beam: n x z-hat-like choices, orthonormal to n.
  const auto& n = beam_->direction();
  if constexpr (D == 2) {
    transverse_[0] = {-n[1], n[0], 0.0};
  } else if constexpr (D == 3) {
    const std::array<double, 3> a =
        std::abs(n[0]) < 0.9 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
    std::array<double, 3> u{n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2],
                            n[0] * a[1] - n[1] * a[0]};
    const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u) c /= norm;
    transverse_[0] = u;
    transverse_[1] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
                      n[0] * u[1] - n[1] * u[0]};
  }
}

template <int D>
void BeamDeposition<D>::evaluate(StageContext<D>& s) {
  const double intensity = beam_->intensity(s.t);
  if (!(intensity > 0.0)) return;
  const auto& n = beam_->direction();
  auto dot = [&](const std::array<double, 3>& u, std::size_t i) {
    double r = 0.0;
    for (int a = 0; a < D; ++a) r += u[a] * s.x[D * i + a];
    return r;
  };
  // Rays: the first call fixes their origin so that a particle at the first particle's
  // transverse position lies at a ray's centre (a lattice aligned with the beam: one ray each).
  if (slabs_.capacity() == 0) {
    for (int k = 0; k + 1 < D; ++k) origin_[k] = dot(transverse_[k], 0) - 0.5 * width_;
  }
  slabs_.clear();
  for (std::size_t i = 0; i < s.n; ++i) {
    if (kappa_[static_cast<std::size_t>(s.matter[i])] <= 0.0) continue;
    const double depth = dot(n, i);
    std::int64_t base[2] = {0, 0};
    double frac[2] = {0.0, 0.0};
    for (int k = 0; k + 1 < D; ++k) {
      const double u = (dot(transverse_[k], i) - origin_[k]) / width_ - 0.5;
      const double b = std::floor(u);
      base[k] = static_cast<std::int64_t>(b);
      frac[k] = u - b;
    }
    const int corners = 1 << (D - 1);
    for (int c = 0; c < corners; ++c) {
      double weight = 1.0;
      std::int64_t ray[2] = {0, 0};
      for (int k = 0; k + 1 < D; ++k) {
        const bool upper = (c >> k) & 1;
        weight *= upper ? frac[k] : 1.0 - frac[k];
        ray[k] = base[k] + (upper ? 1 : 0);
      }
      if (weight > 1e-12) {
        slabs_.push_back({ray[0], ray[1], depth, static_cast<std::int64_t>(i), weight});
      }
    }
  }
  std::sort(slabs_.begin(), slabs_.end(), [](const Slab& a, const Slab& b) {
    if (a.ray0 != b.ray0) return a.ray0 < b.ray0;
    if (a.ray1 != b.ray1) return a.ray1 < b.ray1;
    if (a.depth != b.depth) return a.depth < b.depth;
    return a.particle < b.particle;
  });
  const double area = std::pow(width_, D - 1);
  power_.assign(s.n, 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < slabs_.size();) {
    double in = intensity;
    std::size_t end = k;
    while (end < slabs_.size() && slabs_[end].ray0 == slabs_[k].ray0 &&
           slabs_[end].ray1 == slabs_[k].ray1) {
      const Slab& slab = slabs_[end];
      const std::size_t i = static_cast<std::size_t>(slab.particle);
      const double sigma = slab.weight * s.m[i] / area;
      const double transmitted = std::exp(-kappa_[static_cast<std::size_t>(s.matter[i])] * sigma);
      const double absorbed = area * in * (1.0 - transmitted);
      power_[i] += absorbed;
      total += absorbed;
      in *= transmitted;
      ++end;
    }
    k = end;
  }
  for (std::size_t i = 0; i < s.n; ++i) s.de[i] += power_[i] / s.m[i];
  if (s.dExternal) *s.dExternal += total;
}

template class BeamDeposition<1>;
template class BeamDeposition<2>;
template class BeamDeposition<3>;

}  // namespace pecm
