#pragma once
// Module "rkpm-hydro": the SPH equations (physics/sph/SphHydro.hpp) with grad W replaced by the
// full gradient of the volume-weighted reproducing kernel of order n_c (RkCorrection.hpp).
#include "physics/rkpm/RkCorrection.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

template <int D>
using RkpmHydro = SphHydro<D, RkCorrection<D>>;

extern template class SphHydro<1, RkCorrection<1>>;
extern template class SphHydro<2, RkCorrection<2>>;
extern template class SphHydro<3, RkCorrection<3>>;

}  // namespace pecm
