#include "physics/rkpm/RkpmHydro.hpp"

#include "framework/scene/Scene.hpp"
#include "physics/sph/SphHydro.ipp"

namespace pecm {

template <int D>
RkCorrection<D>::RkCorrection(const RunSetup<D>& setup) {
  if (auto options = setup.scene.root.optionalTable("rkpm")) {
    const long order = options->integer("order", 1);
    if (order < 0 || order > 2) {
      options->fail("order", "must be 0, 1 or 2 (got " + std::to_string(order) + ")");
    }
    order_ = static_cast<int>(order);
  }
  if (order_ == 0) kernels_.template emplace<0>();
  if (order_ == 1) kernels_.template emplace<1>();
  if (order_ == 2) kernels_.template emplace<2>();
}

template class RkCorrection<1>;
template class RkCorrection<2>;
template class RkCorrection<3>;
template class SphHydro<1, RkCorrection<1>>;
template class SphHydro<2, RkCorrection<2>>;
template class SphHydro<3, RkCorrection<3>>;

}  // namespace pecm
