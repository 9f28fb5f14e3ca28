// Implementation of ReproducingKernel (included by ReproducingKernel.hpp).
#include <cmath>

namespace pecm {

template <int D, int Order>
template <int Ord>
bool ReproducingKernel<D, Order>::solve(const Eigen::Matrix<double, K, K>& M,
                                        const std::array<Eigen::Matrix<double, K, K>, D>& dM,
                                        RkCoefficients<D, Order>& out) const {
  constexpr int k = rkBasisSize(D, Ord);
  if constexpr (k == 1) {  // Shepard: C = 1 / M_00 (no LDLT for a 1 x 1 system)
    const double m00 = M(0, 0);
    if (!(m00 > 0.0) || !std::isfinite(m00)) return false;
    out.C.setZero();
    out.dC.setZero();
    out.C[0] = 1.0 / m00;
    for (int g = 0; g < D; ++g) out.dC(0, g) = -dM[g](0, 0) / (m00 * m00);
    return out.dC.allFinite();
  }
  const Eigen::Matrix<double, k, k> m = M.template topLeftCorner<k, k>();
  const Eigen::LDLT<Eigen::Matrix<double, k, k>> ldlt(m);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  // LDLT solves singular systems in a least-squares way, so check the pivots themselves.
  const auto pivots = ldlt.vectorD().cwiseAbs();
  if (!(pivots.minCoeff() > 1e-12 * pivots.maxCoeff()) || !(ldlt.rcond() > 1e-12)) return false;
  Eigen::Matrix<double, k, 1> e1 = Eigen::Matrix<double, k, 1>::Zero();
  e1[0] = 1.0;
  const Eigen::Matrix<double, k, 1> C = ldlt.solve(e1);
  if (!C.allFinite()) return false;
  out.C.setZero();
  out.dC.setZero();
  out.C.template head<k>() = C;
  for (int g = 0; g < D; ++g) {
    const Eigen::Matrix<double, k, 1> rhs = -(dM[g].template topLeftCorner<k, k>() * C);
    out.dC.col(g).template head<k>() = ldlt.solve(rhs);
  }
  return out.dC.allFinite();
}

template <int D, int Order>
template <class Kernel>
void ReproducingKernel<D, Order>::compute(const StageContext<D>& s, std::span<const double> w) {
  using Matrix = Eigen::Matrix<double, K, K>;
  coefficients_.resize(s.n);
  const double support2 = Kernel::kSupport * Kernel::kSupport;
  for (std::size_t i = 0; i < s.n; ++i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double hi = s.h[i];
    RkCoefficients<D, Order>& out = coefficients_[i];
    out.h = hi;
    Matrix M = Matrix::Zero();
    std::array<Matrix, D> dM;
    for (auto& d : dM) d.setZero();
    // Self term: x_ii = 0, P(0) = e_1, grad W(0) = 0, but d_g P(0) != 0.
    {
      const double Wii = kernelValue<Kernel, D>(0.0, hi);
      const typename Basis::Vector P0 = Basis::values(Vec<D>::Zero(), hi);
      const typename Basis::Jacobian dP0 = Basis::gradients(Vec<D>::Zero(), hi);
      M += w[i] * Wii * P0 * P0.transpose();
      for (int g = 0; g < D; ++g) {
        const Matrix sym = dP0.col(g) * P0.transpose();
        dM[g] += w[i] * Wii * (sym + sym.transpose());
      }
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
      const double wj = w[static_cast<std::size_t>(j)];
      const Matrix PP = P * P.transpose();
      M += wj * W * PP;
      for (int g = 0; g < D; ++g) {
        const Matrix sym = dP.col(g) * P.transpose();
        dM[g] += wj * ((sym + sym.transpose()) * W + PP * gradW[g]);
      }
    }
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
}

}  // namespace pecm
