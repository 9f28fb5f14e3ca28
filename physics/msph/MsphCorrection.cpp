// MSPH's gradient rows (MsphCorrection.hpp), compiled once per dimension and kernel.
#include "physics/msph/MsphCorrection.hpp"

#include <span>

#include "framework/base/Parallel.hpp"
#include "framework/module/PairLoop.hpp"

namespace pecm {

template <int D>
template <class Kernel>
void MsphCorrection<D>::computeRows(const StageContext<D>& s) {
  using Matrix = Eigen::Matrix<double, K, K>;
  rows_.resize(s.n);
  const std::span<const double> volumes = s.volumes();
  parallelFor(s.n, [&](std::size_t i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double hi = s.h[i];
    const double Vi = volumes[i];
    Matrix A = Vi * System::template testFunctions<Kernel>(Vec<D>::Zero(), 0.0, hi) *
               System::taylorTerms(Vec<D>::Zero()).transpose();
    forEachPair<Kernel>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      A += volumes[static_cast<std::size_t>(pair.j)] *
           System::template testFunctions<Kernel>(pair.xij, pair.r, pair.hij) *
           System::taylorTerms(pair.xij).transpose();
    });
    rows_[i] = solveRows(A);
  });
}

template <int D>
typename MsphCorrection<D>::System::Rows MsphCorrection<D>::solveRows(
    const Eigen::Matrix<double, K, K>& A) {
  typename System::Rows R = System::Rows::Zero();
  const Eigen::PartialPivLU<Eigen::Matrix<double, K, K>> lu(A);
  if (lu.rcond() > 1e-12) {
    R = lu.inverse().template middleRows<D>(1);
    if (R.allFinite()) return R;
  }
#pragma omp atomic
  ++fallbacks_;
  constexpr int k1 = 1 + D;
  const Eigen::Matrix<double, k1, k1> A1 = A.template topLeftCorner<k1, k1>();
  const Eigen::PartialPivLU<Eigen::Matrix<double, k1, k1>> lu1(A1);
  R.setZero();
  if (lu1.rcond() > 1e-12) {
    R.template leftCols<k1>() = lu1.inverse().template middleRows<D>(1);
    if (R.allFinite()) return R;
  }
  R.setZero();
  for (int a = 0; a < D; ++a) R(a, 1 + a) = 1.0;
  return R;
}

#define PECM_MSPH(D)                                                                       \
  template class MsphCorrection<D>;                                                        \
  template void MsphCorrection<D>::computeRows<CubicSplineKernel>(const StageContext<D>&); \
  template void MsphCorrection<D>::computeRows<WendlandC2Kernel>(const StageContext<D>&);  \
  template void MsphCorrection<D>::computeRows<QuinticSplineKernel>(const StageContext<D>&);
PECM_MSPH(1)
PECM_MSPH(2)
PECM_MSPH(3)

}  // namespace pecm
