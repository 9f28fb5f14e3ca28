#include "framework/kernels/Kernels.hpp"

#include <cmath>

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

NeighbourNumber neighbourNumber(int dimension, double support, double eta) {
  const double radius = support * eta;  // in lattice spacings
  const long reach = static_cast<long>(std::ceil(radius));
  long count = 0;
  const long ky = dimension >= 2 ? reach : 0, kz = dimension >= 3 ? reach : 0;
  for (long i = -reach; i <= reach; ++i) {
    for (long j = -ky; j <= ky; ++j) {
      for (long k = -kz; k <= kz; ++k) {
        const double r2 = static_cast<double>(i * i + j * j + k * k);
        if (r2 > 0.0 && r2 < radius * radius) ++count;
      }
    }
  }
  constexpr double pi = 3.14159265358979323846;
  const double continuum = dimension == 1   ? 2.0 * radius
                           : dimension == 2 ? pi * radius * radius
                                            : 4.0 * pi / 3.0 * radius * radius * radius;
  return {count, continuum};
}

}  // namespace pecm
