#include "physics/cspm/CspmHydro.hpp"

#include "physics/sph/SphHydro.ipp"

namespace pecm {

template class SphHydro<1, CspmCorrection<1>>;
template class SphHydro<2, CspmCorrection<2>>;
template class SphHydro<3, CspmCorrection<3>>;

}  // namespace pecm
