#include "physics/msph/MsphHydro.hpp"

#include "physics/sph/SphHydro.ipp"

namespace pecm {

template class SphHydro<1, MsphCorrection<1>>;
template class SphHydro<2, MsphCorrection<2>>;
template class SphHydro<3, MsphCorrection<3>>;

}  // namespace pecm
