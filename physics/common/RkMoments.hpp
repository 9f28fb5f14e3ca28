#pragma once
// The moment matrices of the reproducing kernel (physics/common/ReproducingKernel.hpp) from
// their distinct entries. With the monomial basis P(y), y = x_ij / h_i, every entry of
// M_i = sum_j w_j P P^T W_ij is a moment sum_j w_j W_ij Q_q(y) of one monomial Q_q of degree
// <= 2n (5 distinct moments instead of 9 entries in 1D at n = 2, 35 instead of 100 in 3D), and
// every entry of d_g M_i is sum_j w_j (d_g Q_q W_ij + Q_q d_g W_ij). A pair loop accumulates the
// moments; assemble() spreads them into M and d_g M.
#include <Eigen/Core>
#include <array>

#include "framework/base/Types.hpp"

namespace pecm {

template <int D, int Order>
struct RkMoments {
  static constexpr int kDegree = 2 * Order;
  // Number of monomials of degree <= kDegree in D variables.
  static constexpr int count() {
    int c = 0;
    for (int a = 0; a <= kDegree; ++a)
      for (int b = 0; b <= (D > 1 ? kDegree - a : 0); ++b)
        for (int g = 0; g <= (D > 2 ? kDegree - a - b : 0); ++g) ++c;
    return c;
  }
  static constexpr int Q = count();
  static constexpr int K = Order == 0 ? 1 : (Order == 1 ? 1 + D : 1 + D + D * (D + 1) / 2);
  using Exponents = std::array<int, 3>;

  // The monomials by degree (1, y_a, y_a y_b, ...), each built from an earlier one (parent)
  // times y_axis, and the index of Q_q / y_g (or -1) for the derivatives.
  struct Tables {
    std::array<Exponents, Q> exponent{};
    std::array<int, Q> parent{}, axis{};
    std::array<std::array<int, D>, Q> lower{};
    std::array<std::array<int, K>, K> product{};  // index of P_a P_b
  };
  static constexpr int find(const Tables& t, int n, const Exponents& e) {
    for (int q = 0; q < n; ++q)
      if (t.exponent[q] == e) return q;
    return -1;
  }
  static constexpr Tables tables() {
    Tables t{};
    int n = 1;  // q = 0: the constant
    for (int degree = 1; degree <= kDegree; ++degree) {
      for (int q = 0; q < n; ++q) {
        int deg = 0;
        for (int a = 0; a < D; ++a) deg += t.exponent[q][a];
        if (deg != degree - 1) continue;
        for (int a = 0; a < D; ++a) {
          Exponents e = t.exponent[q];
          ++e[a];
          if (find(t, n, e) >= 0) continue;
          t.exponent[n] = e;
          t.parent[n] = q;
          t.axis[n] = a;
          ++n;
        }
      }
    }
    for (int q = 0; q < Q; ++q) {
      for (int g = 0; g < D; ++g) {
        Exponents e = t.exponent[q];
        t.lower[q][g] = e[g] > 0 ? (--e[g], find(t, Q, e)) : -1;
      }
    }
    // The basis P in ReproducingKernel's order: 1, y_a, y_a y_b (a <= b).
    std::array<Exponents, K> basis{};
    int k = 1;
    for (int a = 0; a < D && Order >= 1; ++a) basis[k++][a] = 1;
    for (int a = 0; a < D && Order >= 2; ++a)
      for (int b = a; b < D; ++b) {
        ++basis[k][a];
        ++basis[k][b];
        ++k;
      }
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) {
        Exponents e{};
        for (int g = 0; g < 3; ++g) e[g] = basis[a][g] + basis[b][g];
        t.product[a][b] = find(t, Q, e);
      }
    return t;
  }
  static constexpr Tables kTables = tables();

  // Q_q(y) and d/dx_g Q_q = e_g Q_{q - unit g} / h for y = x / h.
  static void values(const Vec<D>& x, double h, std::array<double, Q>& q,
                     std::array<std::array<double, Q>, D>& dq) {
    const double hinv = 1.0 / h;
    q[0] = 1.0;
    for (int k = 1; k < Q; ++k) q[k] = q[kTables.parent[k]] * (x[kTables.axis[k]] * hinv);
    for (int g = 0; g < D; ++g) {
      for (int k = 0; k < Q; ++k) {
        const int lo = kTables.lower[k][g];
        dq[g][k] = lo < 0 ? 0.0 : kTables.exponent[k][g] * q[lo] * hinv;
      }
    }
  }

  template <class Matrix>
  static void assemble(const std::array<double, Q>& m,
                       const std::array<std::array<double, Q>, D>& dm, Matrix& M,
                       std::array<Matrix, D>& dM) {
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) {
        const int q = kTables.product[a][b];
        M(a, b) = m[q];
        for (int g = 0; g < D; ++g) dM[g](a, b) = dm[g][q];
      }
  }
};

}  // namespace pecm
