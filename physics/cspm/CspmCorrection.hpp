#pragma once
// CSPM's corrected first derivative (Chen, Beraun & Carney 1999): from the Taylor expansion
//   sum_j V_j (f_j - f_i) grad_i W_ij = A_i grad f_i,  A_i = sum_j V_j grad_i W_ij (x_j - x_i)^T,
// the corrected kernel gradient is A_i^{-1} grad_i W_ij, exact for linear fields when used in
// difference form (which the cspm method's equations are, docs/methods.md). A singular A_i
// (an isolated particle) keeps the plain gradient and is counted as a fallback.
#include <Eigen/Dense>
#include <cmath>
#include <vector>
#include "framework/base/Parallel.hpp"
#include "framework/module/PairLoop.hpp"

#include "physics/sph/KernelGradient.hpp"

namespace pecm {

// The inverse of a correction matrix A (fixed-size closed form), or false when A is singular:
// |det A| < 1e-12 |A|^D, |A| its largest element (an isolated particle).
template <int D>
inline bool invertCorrection(const Eigen::Matrix<double, D, D>& A,
                             Eigen::Matrix<double, D, D>& inv) {
  bool invertible = false;
  const double scale = std::pow(A.cwiseAbs().maxCoeff(), D);
  A.computeInverseWithCheck(inv, invertible, 1e-12 * scale);
  return invertible && scale > 0.0 && inv.allFinite();
}

template <int D>
struct CspmGradient {
  static constexpr bool kSelfTerm = false;
  const std::vector<Eigen::Matrix<double, D, D>>* inverse;
  template <class K>
  Vec<D> pair(std::size_t i, const Vec<D>&, double, double, const Vec<D>& gradW) const {
    return (*inverse)[i] * gradW;
  }
  template <class K>
  Vec<D> self(std::size_t, double) const {
    return Vec<D>::Zero();
  }
};

template <int D>
class CspmCorrection {
 public:
  static constexpr const char* kModuleName = "cspm-hydro";
  static constexpr const char* kOptionsTable = "cspm";
  static constexpr SphFormNames kDefaultForms{"volume", "difference", "difference"};
  explicit CspmCorrection(const RunSetup<D>&) {}

  template <class K, class Sweep>
  void apply(const StageContext<D>& s, Sweep&& sweep) {
    using Matrix = Eigen::Matrix<double, D, D>;
    inverse_.resize(s.n);
    const std::span<const double> volumes = s.volumes();
    parallelFor(s.n, [&](std::size_t i) {
      const Vec<D> xi = s.position(static_cast<Index>(i));
      Matrix A = Matrix::Zero();
      forEachPair<K>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
        A -= volumes[static_cast<std::size_t>(pair.j)] * kernelGradient<K>(pair) *
             pair.xij.transpose();
      });
      Matrix inv = Matrix::Zero();
      if (invertCorrection<D>(A, inv)) {
        inverse_[i] = inv;
      } else {
        inverse_[i].setIdentity();
#pragma omp atomic
        ++fallbacks_;
      }
    });
    sweep(CspmGradient<D>{&inverse_});
  }
  long fallbacks() const {
    return fallbacks_;
  }

 private:
  std::vector<Eigen::Matrix<double, D, D>> inverse_;
  long fallbacks_ = 0;
};

}  // namespace pecm
