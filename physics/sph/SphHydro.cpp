#include "physics/sph/SphHydro.ipp"

namespace pecm {

template class SphHydro<1>;
template class SphHydro<2>;
template class SphHydro<3>;

}  // namespace pecm
