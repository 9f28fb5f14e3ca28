// Implementation of ReproducingKernel (included by ReproducingKernel.hpp).
#include <cmath>

namespace pecm {

template <int D, int Order>
template <int Ord>
bool ReproducingKernel<D, Order>::solve(const Eigen::Matrix<double, K, K>& M,
                                        const std::array<Eigen::Matrix<double, K, K>, D>& dM,
                                        RkCoefficients<D, Order>& out) const {
  constexpr int k = rkBasisSize(D, Ord);
  if constexpr (k == 1) {  // Shepard: C = 1 / M_00
    const double m00 = M(0, 0);
    if (!(m00 > 0.0) || !std::isfinite(m00)) return false;
    out.C.setZero();
    out.dC.setZero();
    out.C[0] = 1.0 / m00;
    for (int g = 0; g < D; ++g) out.dC(0, g) = -dM[g](0, 0) / (m00 * m00);
    return out.dC.allFinite();
  } else {
    using Small = Eigen::Matrix<double, k, k>;
    const Small m = M.template topLeftCorner<k, k>();
    // The explicit inverse (closed form up to 4 x 4, Cholesky beyond) gives the exact 1-norm
    // condition number, so an ill-conditioned M_i is recognised without an estimator.
    Small inv;
    if constexpr (k <= 4) {
      inv = m.inverse();
    } else {
      const Eigen::LLT<Small> llt(m);
      if (llt.info() != Eigen::Success) return false;
      inv = llt.solve(Small::Identity());
    }
    if (!inv.allFinite()) return false;
    const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
    const double invNorm = inv.cwiseAbs().colwise().sum().maxCoeff();
    if (!(norm * invNorm < 1e12)) return false;  // reciprocal condition number below 1e-12
    const Eigen::Matrix<double, k, 1> C = inv.col(0);
    if (!(C[0] > 0.0)) return false;  // M_i not positive definite
    out.C.setZero();
    out.dC.setZero();
    out.C.template head<k>() = C;
    for (int g = 0; g < D; ++g) {
      out.dC.col(g).template head<k>() = -(inv * (dM[g].template topLeftCorner<k, k>() * C));
    }
    return out.dC.allFinite();
  }
}

template <int D, int Order>
template <class Kernel, std::size_t N>
void ReproducingKernel<D, Order>::computeMany(const StageContext<D>& s,
                                              const std::array<std::span<const double>, N>& w,
                                              const std::array<ReproducingKernel*, N>& out) {
  using Matrix = Eigen::Matrix<double, K, K>;
  for (auto* rk : out) rk->coefficients_.resize(s.n);
  const double support2 = Kernel::kSupport * Kernel::kSupport;
  std::array<Matrix, N> M;
  std::array<std::array<Matrix, D>, N> dM;
  for (std::size_t i = 0; i < s.n; ++i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double hi = s.h[i];
    // Self term: x_ii = 0, P(0) = e_1, grad W(0) = 0, but d_g P(0) != 0.
    const double Wii = kernelValue<Kernel, D>(0.0, hi);
    const typename Basis::Vector P0 = Basis::values(Vec<D>::Zero(), hi);
    const typename Basis::Jacobian dP0 = Basis::gradients(Vec<D>::Zero(), hi);
    const Matrix PP0 = P0 * P0.transpose();
    std::array<Matrix, D> sym0;
    for (int g = 0; g < D; ++g) {
      const Matrix a = dP0.col(g) * P0.transpose();
      sym0[g] = a + a.transpose();
    }
    for (std::size_t q = 0; q < N; ++q) {
      const double wi = w[q][i] * Wii;
      M[q] = wi * PP0;
      for (int g = 0; g < D; ++g) dM[q][g] = wi * sym0[g];
    }
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<D> xij = xi - s.position(j);
      const double r2 = xij.squaredNorm();
      const double hij = 0.5 * (hi + s.h[j]);
      if (r2 >= support2 * hij * hij) continue;
      const double r = std::sqrt(r2);
      const double W = kernelValue<Kernel, D>(r, hij);
      const Vec<D> gradW =
          r > 0.0 ? Vec<D>((kernelDerivative<Kernel, D>(r, hij) / r) * xij) : Vec<D>::Zero();
      const typename Basis::Vector P = Basis::values(xij, hi);
      const typename Basis::Jacobian dP = Basis::gradients(xij, hi);
      const Matrix PP = P * P.transpose();
      std::array<Matrix, D> term;
      for (int g = 0; g < D; ++g) {
        const Matrix a = dP.col(g) * P.transpose();
        term[g] = (a + a.transpose()) * W + PP * gradW[g];
      }
      const Matrix PPW = PP * W;
      for (std::size_t q = 0; q < N; ++q) {
        const double wj = w[q][static_cast<std::size_t>(j)];
        M[q] += wj * PPW;
        for (int g = 0; g < D; ++g) dM[q][g] += wj * term[g];
      }
    }
    for (std::size_t q = 0; q < N; ++q) out[q]->solveOwner(i, hi, M[q], dM[q]);
  }
}

template <int D, int Order>
void ReproducingKernel<D, Order>::solveOwner(std::size_t i, double h,
                                             const Eigen::Matrix<double, K, K>& M,
                                             const std::array<Eigen::Matrix<double, K, K>, D>& dM) {
  RkCoefficients<D, Order>& out = coefficients_[i];
  out.h = h;
  bool ok = solve<Order>(M, dM, out);
  if constexpr (Order >= 2) {
    if (!ok) {
      ++fallbacks_;
      ok = solve<1>(M, dM, out);
    }
  }
  if constexpr (Order >= 1) {
    if (!ok) {
      ++fallbacks_;
      ok = solve<0>(M, dM, out);
    }
  }
  if (!ok) {  // an isolated particle without weight: plain kernel
    out.C.setZero();
    out.dC.setZero();
    out.C[0] = 1.0;
  }
}

}  // namespace pecm
