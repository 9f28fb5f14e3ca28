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
#define PECM_RK(D, ORDER)      \
  PECM_RK_KERNELS(D, ORDER, 1) \
  PECM_RK_KERNELS(D, ORDER, 2)

namespace pecm {

PECM_RK(1, 0)
PECM_RK(1, 1)
PECM_RK(1, 2)
PECM_RK(2, 0)
PECM_RK(2, 1)
PECM_RK(2, 2)
PECM_RK(3, 0)
PECM_RK(3, 1)
PECM_RK(3, 2)

}  // namespace pecm
