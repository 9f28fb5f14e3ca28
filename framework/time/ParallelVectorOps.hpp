#pragma once
// The serial N_Vector's operations that ARKODE's explicit steppers use, run over particle-state
// blocks on the OpenMP threads (framework/base/Parallel.hpp). Installed on the integrator's state
// vector, they pass to its clones (N_VClone copies the operations table).
//   Element-wise operations compute exactly what SUNDIALS's serial ones do, special cases of
//   N_VLinearSum included, so a run is bitwise the same as with the serial vector.
//   N_VLinearCombination is fused (one pass: z = c_0 X_0 + c_1 X_1 + ..., added left to right,
//   as SUNDIALS's fallback of N_VScale then N_VLinearSum does it) unless z is one of X_1.. .
//   Sums (dot products, weighted norms) add per-block partials in block order: the same on any
//   thread count; they differ from the serial vector's sums in round-off only. Maxima and minima
//   are exact.
#include <sundials/sundials_nvector.h>

namespace pecm {

void installParallelVectorOps(N_Vector v);

}  // namespace pecm
