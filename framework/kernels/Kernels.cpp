#include "framework/kernels/Kernels.hpp"

namespace pecm {

std::vector<std::string> kernelNames() {
  return {CubicSplineKernel::kName, QuinticSplineKernel::kName, WendlandC2Kernel::kName};
}

bool makeKernel(const std::string& name, KernelVariant& out) {
  if (name == CubicSplineKernel::kName)
    out = CubicSplineKernel{};
  else if (name == WendlandC2Kernel::kName)
    out = WendlandC2Kernel{};
  else if (name == QuinticSplineKernel::kName)
    out = QuinticSplineKernel{};
  else
    return false;
  return true;
}

double kernelSupport(const KernelVariant& k) {
  return std::visit([](auto kernel) { return decltype(kernel)::kSupport; }, k);
}

}  // namespace pecm
