#pragma once
// Module "msph-hydro": the SPH equations (physics/sph/SphHydro.hpp) with grad W replaced by
// MSPH's corrected gradient (MsphCorrection.hpp), self term included.
#include "physics/msph/MsphCorrection.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

template <int D>
using MsphHydro = SphHydro<D, MsphCorrection<D>>;

extern template class SphHydro<1, MsphCorrection<1>>;
extern template class SphHydro<2, MsphCorrection<2>>;
extern template class SphHydro<3, MsphCorrection<3>>;

}  // namespace pecm
