// The template bodies of ReproducingKernel, included by the file that instantiates them
// (ReproducingKernel.cpp).
#include "physics/common/ReproducingKernel.hpp"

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
  using Moments = RkMoments<D, Order>;
  constexpr int Q = Moments::Q;
  for (auto* rk : out) rk->coefficients_.resize(s.n);
  const double support2 = Kernel::kSupport * Kernel::kSupport;
  // Per particle (and so per thread): the moment sums and the pair terms' scratch.
  parallelFor(s.n, [&](std::size_t i) {
    std::array<std::array<double, Q>, N> m;
    std::array<std::array<std::array<double, Q>, D>, N> dm;
    std::array<double, Q> q;
    std::array<std::array<double, Q>, D> dq;
    // One pair's (or the self term's) share of every moment, times its weight.
    auto add = [&](std::size_t j, const Vec<D>& xij, double h, double W, const Vec<D>& gradW) {
      Moments::values(xij, h, q, dq);
      for (std::size_t k = 0; k < N; ++k) {
        const double wj = w[k][j];
        const double wW = wj * W;
        for (int a = 0; a < Q; ++a) m[k][a] += wW * q[a];
        for (int g = 0; g < D; ++g) {
          const double wG = wj * gradW[g];
          for (int a = 0; a < Q; ++a) dm[k][g][a] += wW * dq[g][a] + wG * q[a];
        }
      }
    };
    Matrix M;
    std::array<Matrix, D> dM;
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double hi = s.h[i];
    for (std::size_t k = 0; k < N; ++k) {
      m[k].fill(0.0);
      for (auto& row : dm[k]) row.fill(0.0);
    }
    // Self term: x_ii = 0, P(0) = e_1, grad W(0) = 0, but d_g P(0) != 0.
    add(i, Vec<D>::Zero(), hi, kernelValue<Kernel, D>(0.0, hi), Vec<D>::Zero());
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<D> xij = xi - s.position(j);
      const double r2 = xij.squaredNorm();
      const double hij = 0.5 * (hi + s.h[j]);
      if (r2 >= support2 * hij * hij) continue;
      const double r = std::sqrt(r2);
      const Vec<D> gradW =
          r > 0.0 ? Vec<D>((kernelDerivative<Kernel, D>(r, hij) / r) * xij) : Vec<D>::Zero();
      add(static_cast<std::size_t>(j), xij, hi, kernelValue<Kernel, D>(r, hij), gradW);
    }
    for (std::size_t k = 0; k < N; ++k) {
      Moments::assemble(m[k], dm[k], M, dM);
      out[k]->solveOwner(i, hi, M, dM);
    }
  });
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
#pragma omp atomic
      ++fallbacks_;
      ok = solve<1>(M, dM, out);
    }
  }
  if constexpr (Order >= 1) {
    if (!ok) {
#pragma omp atomic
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
