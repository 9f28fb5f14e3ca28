// The reproducing kernels of every dimension, order and kernel, instantiated once.
#include "physics/common/ReproducingKernel.ipp"

#define PECM_RK_COMPUTE(D, ORDER, KERNEL, N)                                 \
  template void ReproducingKernel<D, ORDER>::computeMany<KERNEL, N>(         \
      const StageContext<D>&, const std::array<std::span<const double>, N>&, \
      const std::array<ReproducingKernel<D, ORDER>*, N>&);
#define PECM_RK_KERNELS(D, ORDER, N)              \
  PECM_RK_COMPUTE(D, ORDER, CubicSplineKernel, N) \
  PECM_RK_COMPUTE(D, ORDER, WendlandC2Kernel, N)  \
  PECM_RK_COMPUTE(D, ORDER, QuinticSplineKernel, N)
// N = 1: one correction (rkpm of every order, crksph); N = 2: PECM's volume- and mass-weighted
// pair (orders 1 and 2).
#define PECM_RK(D)         \
  PECM_RK_KERNELS(D, 0, 1) \
  PECM_RK_KERNELS(D, 1, 1) \
  PECM_RK_KERNELS(D, 2, 1) \
  PECM_RK_KERNELS(D, 1, 2) \
  PECM_RK_KERNELS(D, 2, 2)

namespace pecm {

PECM_RK(1)
PECM_RK(2)
PECM_RK(3)

}  // namespace pecm
