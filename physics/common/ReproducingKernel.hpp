#pragma once
// Reproducing-kernel correction (Liu, Jun & Zhang 1995; Spheral's RKUtilities) of order n:
// with the basis P(x) of monomials up to degree n (1, x, x^2, ... in 1D; 10 terms in 3D at
// n = 2), weights w_j (volumes V_j for RKPM, masses m_j for PECM's mass-weighted correction),
//   M_i = sum_j w_j P(x_ij) P(x_ij)^T W_ij,  M_i C_i = e_1,  W^R_ij = C_i^T P(x_ij) W_ij,
// so that sum_j w_j W^R_ij P(x_ij) = P(0): constants and (for n >= 1) linear fields are
// reproduced, sum_j w_j f_j W^R_ij = f(x_i). The sums run over the neighbours and i itself
// (x_ii = 0). Gradients with respect to the evaluation point x_i:
//   d_g C_i = -M_i^{-1} (d_g M_i) C_i,
//   d_g W^R_ij = (d_g C_i^T P + C_i^T d_g P) W_ij + C_i^T P d_g W_ij,
// the self term j = i included (at x_ii = 0: grad W_ii = 0 but d_g P(0) != 0), which
// reproduce the gradients of the same fields to round-off: the gradient is that of the
// approximation sum_j w_j f_j W^R(x - x_j) at x = x_i, particles held fixed. x_ij = x_i - x_j;
// coordinates are scaled by h_i inside P so that M_i is well scaled. An ill-conditioned M_i (a free
// surface, a vacuum edge, an isolated particle: reciprocal 1-norm condition number below 1e-12,
// from the explicit inverse) falls back to order n - 1, down to 0 (Shepard normalisation); the
// number of fallbacks is counted.
// The moment sums and solves (ReproducingKernel.ipp) are compiled once, in
// ReproducingKernel.cpp, for every dimension, order and kernel (computeMany with N = 1, 2); the
// per-pair functions below are inline.
#include <Eigen/Dense>
#include <array>
#include <span>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/module/StageContext.hpp"
#include "physics/common/RkMoments.hpp"

namespace pecm {

constexpr int rkBasisSize(int D, int order) {
  return order == 0 ? 1 : (order == 1 ? 1 + D : 1 + D + D * (D + 1) / 2);
}

// Monomials up to degree 2 of y = x / h and their derivatives with respect to x.
template <int D, int Order>
struct RkBasis {
  static constexpr int K = rkBasisSize(D, Order);
  using Vector = Eigen::Matrix<double, K, 1>;
  using Jacobian = Eigen::Matrix<double, K, D>;
  static Vector values(const Vec<D>& x, double h) {
    Vector P;
    P[0] = 1.0;
    if constexpr (Order >= 1) {
      for (int a = 0; a < D; ++a) P[1 + a] = x[a] / h;
    }
    if constexpr (Order >= 2) {
      int k = 1 + D;
      for (int a = 0; a < D; ++a) {
        for (int b = a; b < D; ++b) P[k++] = x[a] * x[b] / (h * h);
      }
    }
    return P;
  }
  static Jacobian gradients(const Vec<D>& x, double h) {
    Jacobian dP = Jacobian::Zero();
    if constexpr (Order >= 1) {
      for (int a = 0; a < D; ++a) dP(1 + a, a) = 1.0 / h;
    }
    if constexpr (Order >= 2) {
      int k = 1 + D;
      for (int a = 0; a < D; ++a) {
        for (int b = a; b < D; ++b) {
          dP(k, a) += x[b] / (h * h);
          dP(k, b) += x[a] / (h * h);
          ++k;
        }
      }
    }
    return dP;
  }
};

// Correction coefficients of one particle, stored at the highest order; a particle that fell
// back to a lower order has the higher coefficients zero.
template <int D, int Order>
struct RkCoefficients {
  using Basis = RkBasis<D, Order>;
  typename Basis::Vector C;
  typename Basis::Jacobian dC;  // column g: d_g C
  double h = 1.0;               // the scale used in P
};

template <int D, int Order>
class ReproducingKernel {
 public:
  using Basis = RkBasis<D, Order>;
  static constexpr int K = Basis::K;
  static constexpr int kOrder = Order;

  // Coefficients of the owners [0, n) of s with weights w (real then ghost, size nAll).
  template <class Kernel>
  void compute(const StageContext<D>& s, std::span<const double> w) {
    computeMany<Kernel, 1>(s, {w}, {this});
  }
  // The coefficients of N corrections with different weights (PECM's volume- and mass-weighted
  // kernels) in one pass over the pairs: W, grad W and P(x_ij) are shared.
  template <class Kernel, std::size_t N>
  static void computeMany(const StageContext<D>& s, const std::array<std::span<const double>, N>& w,
                          const std::array<ReproducingKernel*, N>& out);

  const RkCoefficients<D, Order>& operator[](std::size_t i) const { return coefficients_[i]; }
  // Extends the coefficients to the ghosts [n, nAll): a periodic image copies its source, a
  // mirror image flips the sign of every basis term odd in the mirror axis (x_a, and x_a x_b
  // with b != a) and of every derivative along it.
  void extendToGhosts(const StageContext<D>& s) {
    const auto& images = s.ghosts->images();
    coefficients_.resize(s.n + images.size());
    s.ghosts->fillRemote(coefficients_.data(), s.n);
    for (std::size_t k = s.ghosts->localBegin(); k < images.size(); ++k) {
      RkCoefficients<D, Order> c = coefficients_[static_cast<std::size_t>(images[k].source)];
      if (images[k].scale < 0.0) {
        const int m = images[k].axis;
        if constexpr (Order >= 1) flipRow(c, 1 + m);
        if constexpr (Order >= 2) {
          int row = 1 + D;
          for (int a = 0; a < D; ++a) {
            for (int b = a; b < D; ++b, ++row) {
              if ((a == m) != (b == m)) flipRow(c, row);
            }
          }
        }
        c.dC.col(m) *= -1.0;
      }
      coefficients_[s.n + k] = c;
    }
  }
  long fallbacks() const { return fallbacks_; }

  // W^R_ij and grad_i W^R_ij for owner i, x_ij, W_ij and grad_i W_ij.
  double value(std::size_t i, const Vec<D>& xij, double W) const {
    const auto& c = coefficients_[i];
    return c.C.dot(Basis::values(xij, c.h)) * W;
  }
  Vec<D> gradient(std::size_t i, const Vec<D>& xij, double W, const Vec<D>& gradW) const {
    const auto& c = coefficients_[i];
    return gradient(i, Basis::values(xij, c.h), Basis::gradients(xij, c.h), W, gradW);
  }
  // The same with the basis P(x_ij) and its Jacobian already evaluated at the owner's h_i (pair
  // loops that apply several corrections of the same owner share them).
  Vec<D> gradient(std::size_t i, const typename Basis::Vector& P,
                  const typename Basis::Jacobian& dP, double W, const Vec<D>& gradW) const {
    const auto& c = coefficients_[i];
    return (c.dC.transpose() * P + dP.transpose() * c.C) * W + c.C.dot(P) * gradW;
  }
  // (d C_i)^T P(x_ij): the coefficients' share of the full gradient, divided by W_ij.
  Vec<D> coefficientGradient(std::size_t i, const typename Basis::Vector& P) const {
    return coefficients_[i].dC.transpose() * P;
  }
  Vec<D> kernelGradient(std::size_t i, const typename Basis::Vector& P,
                        const typename Basis::Jacobian& dP, double W, const Vec<D>& gradW) const {
    const auto& c = coefficients_[i];
    return dP.transpose() * c.C * W + c.C.dot(P) * gradW;
  }
  // The kernel-only gradient C_i^T grad_i [P(x_ij) W_ij], coefficients held fixed (the reading
  // of an integration by parts in which the correction is a function of x_i - x_j alone).
  Vec<D> kernelGradient(std::size_t i, const Vec<D>& xij, double W, const Vec<D>& gradW) const {
    const auto& c = coefficients_[i];
    return Basis::gradients(xij, c.h).transpose() * c.C * W +
           c.C.dot(Basis::values(xij, c.h)) * gradW;
  }

  // grad_i W^R_ii: the self term (x_ii = 0, grad W_ii = 0).
  Vec<D> selfGradient(std::size_t i, double Wii) const {
    return gradient(i, Vec<D>::Zero(), Wii, Vec<D>::Zero());
  }

 private:
  void solveOwner(std::size_t i, double h, const Eigen::Matrix<double, K, K>& M,
                  const std::array<Eigen::Matrix<double, K, K>, D>& dM);
  template <int Ord>
  bool solve(const Eigen::Matrix<double, K, K>& M,
             const std::array<Eigen::Matrix<double, K, K>, D>& dM,
             RkCoefficients<D, Order>& out) const;

  static void flipRow(RkCoefficients<D, Order>& c, int row) {
    c.C[row] = -c.C[row];
    c.dC.row(row) *= -1.0;
  }

  std::vector<RkCoefficients<D, Order>> coefficients_;
  long fallbacks_ = 0;
};

}  // namespace pecm
