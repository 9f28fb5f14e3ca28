#pragma once
// Smoothing kernels W(r, h) = sigma_D / h^D f(q), q = r / h, normalised in 1, 2 and 3 dimensions.
// Each kernel is a stateless type so that pair loops are instantiated per kernel (no virtual call
// per pair); KernelVariant selects one at run time, dispatched once per sweep with std::visit.
//   CubicSplineKernel    M4 B-spline, Monaghan (1992), support 2h.
//   WendlandC2Kernel     Wendland (1995) C2 function, support 2h (1D: Wu's C2 form).
//   QuinticSplineKernel  M6 B-spline, Morris (1997), support 3h.
#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

namespace pecm {

struct CubicSplineKernel {
  static constexpr double kSupport = 2.0;
  static constexpr const char* kName = "cubic_spline";
  template <int D>
  static constexpr double sigma() {
    if constexpr (D == 1) return 2.0 / 3.0;
    if constexpr (D == 2) return 10.0 / (7.0 * std::numbers::pi);
    if constexpr (D == 3) return 1.0 / std::numbers::pi;
  }
  template <int D>
  static double shape(double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  template <int D>
  static double shapeDerivative(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
  template <int D>
  static double shapeSecondDerivative(double q) {
    if (q < 1.0) return -3.0 + 4.5 * q;
    if (q < 2.0) return 1.5 * (2.0 - q);
    return 0.0;
  }
};

struct WendlandC2Kernel {
  static constexpr double kSupport = 2.0;
  static constexpr const char* kName = "wendland_c2";
  template <int D>
  static constexpr double sigma() {
    if constexpr (D == 1) return 5.0 / 8.0;
    if constexpr (D == 2) return 7.0 / (4.0 * std::numbers::pi);
    if constexpr (D == 3) return 21.0 / (16.0 * std::numbers::pi);
  }
  template <int D>
  static double shape(double q) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (D == 1)
      return t * t * t * (1.5 * q + 1.0);
    else
      return t * t * t * t * (2.0 * q + 1.0);
  }
  template <int D>
  static double shapeDerivative(double q) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (D == 1)
      return -1.5 * t * t * (1.5 * q + 1.0) + 1.5 * t * t * t;
    else
      return -5.0 * q * t * t * t;
  }
  template <int D>
  static double shapeSecondDerivative(double q) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (D == 1)
      return 1.5 * t * (1.5 * q + 1.0) - 4.5 * t * t;
    else
      return -5.0 * t * t * t + 7.5 * q * t * t;
  }
};

struct QuinticSplineKernel {
  static constexpr double kSupport = 3.0;
  static constexpr const char* kName = "quintic_spline";
  template <int D>
  static constexpr double sigma() {
    if constexpr (D == 1) return 1.0 / 120.0;
    if constexpr (D == 2) return 7.0 / (478.0 * std::numbers::pi);
    if constexpr (D == 3) return 1.0 / (120.0 * std::numbers::pi);
  }
  template <int D>
  static double shape(double q) {
    auto p5 = [](double t) { return t > 0.0 ? t * t * t * t * t : 0.0; };
    return p5(3.0 - q) - 6.0 * p5(2.0 - q) + 15.0 * p5(1.0 - q);
  }
  template <int D>
  static double shapeDerivative(double q) {
    auto p4 = [](double t) { return t > 0.0 ? t * t * t * t : 0.0; };
    return -5.0 * (p4(3.0 - q) - 6.0 * p4(2.0 - q) + 15.0 * p4(1.0 - q));
  }
  template <int D>
  static double shapeSecondDerivative(double q) {
    auto p3 = [](double t) { return t > 0.0 ? t * t * t : 0.0; };
    return 20.0 * (p3(3.0 - q) - 6.0 * p3(2.0 - q) + 15.0 * p3(1.0 - q));
  }
};

// The neighbour number of a resolution eta = h / dx with a kernel of support `support` h: the
// points of a cubic lattice closer than support * eta spacings to one of them (itself excluded),
// and the continuum value V_D (support eta)^D: 2 s eta, pi (s eta)^2, 4 pi / 3 (s eta)^3
// (SWIFT's "48 neighbours" in 3D are the continuum value at support * eta = 2.254).
struct NeighbourNumber {
  long lattice = 0;
  double continuum = 0.0;
};
NeighbourNumber neighbourNumber(int dimension, double support, double eta);

template <int N>
inline double intPow(double x) {
  if constexpr (N == 0)
    return 1.0;
  else
    return x * intPow<N - 1>(x);
}

// W(r, h) for kernel K in D dimensions.
template <class K, int D>
inline double kernelValue(double r, double h) {
  const double hinv = 1.0 / h;
  return K::template sigma<D>() * intPow<D>(hinv) * K::template shape<D>(r * hinv);
}

// dW/dr (r, h) from hinv = 1 / h (pair loops that keep 1/h per particle: no division per pair).
template <class K, int D>
inline double kernelDerivativeOfInverse(double r, double hinv) {
  return K::template sigma<D>() * intPow<D + 1>(hinv) * K::template shapeDerivative<D>(r * hinv);
}

// dW/dr (r, h); grad_i W_ij = dW/dr(r_ij) x_ij / r_ij.
template <class K, int D>
inline double kernelDerivative(double r, double h) {
  return kernelDerivativeOfInverse<K, D>(r, 1.0 / h);
}

// d^2W/dr^2 (r, h).
template <class K, int D>
inline double kernelSecondDerivative(double r, double h) {
  const double hinv = 1.0 / h;
  return K::template sigma<D>() * intPow<D + 2>(hinv) *
         K::template shapeSecondDerivative<D>(r * hinv);
}

using KernelVariant = std::variant<CubicSplineKernel, WendlandC2Kernel, QuinticSplineKernel>;

// The registered kernel names, for error messages and `pecm list`.
std::vector<std::string> kernelNames();
// Kernel by name; returns false if the name is unknown.
bool makeKernel(const std::string& name, KernelVariant& out);
double kernelSupport(const KernelVariant& k);

}  // namespace pecm
