#pragma once
// MSPH's kernel gradient (Zhang & Batra 2004): the second-order Taylor expansion
//   f_j = f_i + d_j . grad f_i + 1/2 d_j^T H_i d_j,   d_j = x_j - x_i,
// multiplied by the test functions psi = {W_ij, grad_i W_ij, the Hessian of W_ij (a <= b)} and
// summed with V_j (j = i included) gives the (1 + D + D(D+1)/2) system A_i u_i = sum_j V_j f_j
// psi_j for u_i = (f_i, grad f_i, H_i): 3, 6, 10 unknowns in 1D, 2D, 3D. The gradient rows R_i
// of A_i^{-1} make the corrected kernel gradient G_ij = R_i psi_j, exact for quadratic fields:
// sum_j V_j G_ij = 0, sum_j V_j G_ij x_j = I. A singular A_i (free surface, vacuum edge) falls
// back to the first-order system {W, grad W} x {1, d} (CSPM with the function row), then to
// the plain gradient, and is counted.
#include <Eigen/Dense>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/module/PairLoop.hpp"
#include "physics/sph/KernelGradient.hpp"

namespace pecm {

template <int D>
struct MsphSystem {
  static constexpr int K = 1 + D + D * (D + 1) / 2;
  using Vector = Eigen::Matrix<double, K, 1>;
  using Rows = Eigen::Matrix<double, D, K>;

  // Test functions psi at x_ij (Hessian entries a <= b).
  template <class Kernel>
  static Vector testFunctions(const Vec<D>& xij, double r, double h) {
    Vector psi;
    const double W = kernelValue<Kernel, D>(r, h);
    const double d2 = kernelSecondDerivative<Kernel, D>(r, h);
    psi[0] = W;
    Eigen::Matrix<double, D, D> hess;
    if (r > 0.0) {
      const double d1r = kernelDerivative<Kernel, D>(r, h) / r;
      const Vec<D> n = xij / r;
      for (int a = 0; a < D; ++a) psi[1 + a] = d1r * xij[a];
      hess = (d2 - d1r) * n * n.transpose() + d1r * Eigen::Matrix<double, D, D>::Identity();
    } else {
      for (int a = 0; a < D; ++a) psi[1 + a] = 0.0;
      hess = d2 * Eigen::Matrix<double, D, D>::Identity();  // the limit r -> 0
    }
    int k = 1 + D;
    for (int a = 0; a < D; ++a) {
      for (int b = a; b < D; ++b) psi[k++] = hess(a, b);
    }
    return psi;
  }
  // Taylor terms at d = x_j - x_i = -x_ij: 1, d_a, d_a^2 / 2, d_a d_b (a < b).
  static Vector taylorTerms(const Vec<D>& xij) {
    Vector T;
    T[0] = 1.0;
    for (int a = 0; a < D; ++a) T[1 + a] = -xij[a];
    int k = 1 + D;
    for (int a = 0; a < D; ++a) {
      for (int b = a; b < D; ++b) T[k++] = (a == b ? 0.5 : 1.0) * xij[a] * xij[b];
    }
    return T;
  }
};

template <int D>
struct MsphGradient {
  static constexpr bool kSelfTerm = true;
  using System = MsphSystem<D>;
  const std::vector<typename System::Rows>* rows;
  template <class K>
  Vec<D> pair(std::size_t i, const Vec<D>& xij, double r, double hij, const Vec<D>&) const {
    return (*rows)[i] * System::template testFunctions<K>(xij, r, hij);
  }
  template <class K>
  Vec<D> self(std::size_t i, double hi) const {
    return (*rows)[i] * System::template testFunctions<K>(Vec<D>::Zero(), 0.0, hi);
  }
};

template <int D>
class MsphCorrection {
 public:
  static constexpr const char* kModuleName = "msph-hydro";
  static constexpr const char* kOptionsTable = "msph";
  static constexpr SphFormNames kDefaultForms{"volume", "difference", "difference"};
  using System = MsphSystem<D>;
  static constexpr int K = System::K;
  MsphCorrection() = default;
  explicit MsphCorrection(const RunSetup<D>&) {}

  template <class Kernel, class Sweep>
  void apply(const StageContext<D>& s, Sweep&& sweep) {
    computeRows<Kernel>(s);
    sweep(MsphGradient<D>{&rows_});
  }
  long fallbacks() const { return fallbacks_; }

 private:
  // The gradient rows of every owner (MsphCorrection.cpp, compiled once per dimension and
  // kernel).
  template <class Kernel>
  void computeRows(const StageContext<D>& s);
  // Gradient rows of A^{-1}; on a singular A the first-order block, then the plain gradient
  // (the rows that pick grad W out of psi).
  typename System::Rows solveRows(const Eigen::Matrix<double, K, K>& A);

  std::vector<typename System::Rows> rows_;
  long fallbacks_ = 0;
};

}  // namespace pecm
