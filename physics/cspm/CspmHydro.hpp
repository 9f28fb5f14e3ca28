#pragma once
// Module "cspm-hydro": the Euler equations in difference form with CSPM's corrected first
// derivative (CspmCorrection.hpp): volume-weighted continuity, the difference momentum form
//   dv_i/dt = -(1/rho_i) sum_j V_j (p_j - p_i) A_i^{-1} grad_i W_ij - viscosity,
// and de_i/dt = (p_i / rho_i) sum_j V_j v_ij . A_i^{-1} grad_i W_ij + viscous work + heat flux.
// Each of these is exact for linear fields; none conserves momentum or energy exactly.
#include "physics/cspm/CspmCorrection.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

template <int D>
using CspmHydro = SphHydro<D, CspmCorrection<D>>;

extern template class SphHydro<1, CspmCorrection<1>>;
extern template class SphHydro<2, CspmCorrection<2>>;
extern template class SphHydro<3, CspmCorrection<3>>;

}  // namespace pecm
