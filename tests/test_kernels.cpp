// Kernel normalisation and derivative tests: Gauss-Legendre quadrature on each polynomial piece
// of the radial profile is exact, so the integrals must hold to round-off in 1D, 2D and 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/kernels/Kernels.hpp"

using namespace pecm;

namespace {

// Integral over [a, b] of f with 8-point Gauss-Legendre (exact for degree <= 15).
template <class F>
double gauss(F f, double a, double b) {
  static const double x[] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                             0.9602898564975363};
  static const double w[] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                             0.1012285362903763};
  double s = 0.0;
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  for (int k = 0; k < 4; ++k) s += w[k] * (f(m + r * x[k]) + f(m - r * x[k]));
  return s * r;
}

// Integral over the kernel's support of f(r) times the surface of the unit sphere in D dims.
template <class K, int D, class F>
double radial(F f) {
  const double surface = D == 1 ? 2.0 : (D == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi);
  double s = 0.0;
  for (int piece = 0; piece < static_cast<int>(K::kSupport); ++piece) {
    s += gauss([&](double r) { return f(r) * std::pow(r, D - 1); }, piece, piece + 1.0);
  }
  return surface * s;
}

template <class K, int D>
void checkKernel() {
  const double h = 1.0;
  const double integral = radial<K, D>([&](double r) { return kernelValue<K, D>(r, h); });
  EXPECT_NEAR(integral, 1.0, 1e-10) << K::kName << " D=" << D;
  // grad W integrates to zero: its x-component is odd in x. With integration by parts the first
  // moment int x . grad W dV = -D int W dV tests the derivative's normalisation as well.
  const double moment = radial<K, D>([&](double r) { return r * kernelDerivative<K, D>(r, h); });
  EXPECT_NEAR(moment, -static_cast<double>(D), 1e-10) << K::kName << " D=" << D;
  // d/dx W(|x|) along one axis, integrated over each polynomial piece on both sides.
  double odd = 0.0;
  for (int piece = 0; piece < static_cast<int>(K::kSupport); ++piece) {
    auto dWdx = [&](double x) { return kernelDerivative<K, D>(std::abs(x), h) * (x > 0 ? 1 : -1); };
    odd += gauss(dWdx, piece, piece + 1.0) + gauss(dWdx, -piece - 1.0, -piece);
  }
  EXPECT_NEAR(odd, 0.0, 1e-10);
  // dW/dr against a centred difference of W, away from the piece boundaries.
  for (double r : {0.3, 0.8, 1.4, 1.7, 2.5}) {
    if (r >= K::kSupport) continue;
    const double d = 1e-6;
    const double fd = (kernelValue<K, D>(r + d, h) - kernelValue<K, D>(r - d, h)) / (2 * d);
    const double dW = kernelDerivative<K, D>(r, h);
    EXPECT_NEAR(dW, fd, 1e-7 * std::max(1.0, std::abs(fd)));
  }
  // Scaling with h: W(r, h) = W(r/h, 1) / h^D.
  const double scaled = kernelValue<K, D>(0.6, 2.0);
  const double unit = kernelValue<K, D>(0.3, 1.0) / std::pow(2.0, D);
  EXPECT_NEAR(scaled, unit, 1e-14);
}

}  // namespace

TEST(Kernels, CubicSplineNormalised) {
  checkKernel<CubicSplineKernel, 1>();
  checkKernel<CubicSplineKernel, 2>();
  checkKernel<CubicSplineKernel, 3>();
}

TEST(Kernels, WendlandC2Normalised) {
  checkKernel<WendlandC2Kernel, 1>();
  checkKernel<WendlandC2Kernel, 2>();
  checkKernel<WendlandC2Kernel, 3>();
}

TEST(Kernels, QuinticSplineNormalised) {
  checkKernel<QuinticSplineKernel, 1>();
  checkKernel<QuinticSplineKernel, 2>();
  checkKernel<QuinticSplineKernel, 3>();
}

TEST(Kernels, ByName) {
  KernelVariant k;
  for (const auto& n : kernelNames()) EXPECT_TRUE(makeKernel(n, k)) << n;
  EXPECT_FALSE(makeKernel("gaussian", k));
  ASSERT_TRUE(makeKernel("quintic_spline", k));
  EXPECT_EQ(kernelSupport(k), 3.0);
}

namespace {

// d^2W/dr^2 against a central difference of dW/dr, away from the spline knots.
template <class K, int D>
void checkSecondDerivative() {
  const double h = 0.7;
  for (double q = 0.05; q < K::kSupport - 0.01; q += 0.0731) {
    const double r = q * h, dr = 1e-6 * h;
    const double fd =
        (kernelDerivative<K, D>(r + dr, h) - kernelDerivative<K, D>(r - dr, h)) / (2.0 * dr);
    const double tolerance = 1e-6 * kernelValue<K, D>(0.0, h) / (h * h);
    const double exact = kernelSecondDerivative<K, D>(r, h);
    EXPECT_NEAR(exact, fd, tolerance) << K::kName << " D=" << D << " q=" << q;
  }
}

}  // namespace

TEST(Kernels, SecondDerivativesMatchFiniteDifferences) {
  checkSecondDerivative<CubicSplineKernel, 1>();
  checkSecondDerivative<CubicSplineKernel, 3>();
  checkSecondDerivative<WendlandC2Kernel, 1>();
  checkSecondDerivative<WendlandC2Kernel, 2>();
  checkSecondDerivative<WendlandC2Kernel, 3>();
  checkSecondDerivative<QuinticSplineKernel, 2>();
}

// The neighbour number: the lattice count and the continuum value V_D (s eta)^D.
TEST(Kernels, NeighbourNumberOfALattice) {
  // 1D at eta 1.5 (support 3 spacings, exclusive): +-1, +-2.
  EXPECT_EQ(neighbourNumber(1, 2.0, 1.5).lattice, 4);
  EXPECT_DOUBLE_EQ(neighbourNumber(1, 2.0, 1.5).continuum, 6.0);
  // 2D at eta 1.5: the points with i^2 + j^2 < 9 besides the centre, the 5 x 5 square's 24.
  EXPECT_EQ(neighbourNumber(2, 2.0, 1.5).lattice, 24);
  // 3D at eta 1.5: 4 pi / 3 * 27 = 113.1 (issue 24's "113 neighbours"); the cubic lattice has
  // 92 (the 5^3 cube less its 32 points with i^2 + j^2 + k^2 >= 9, less the centre).
  EXPECT_NEAR(neighbourNumber(3, 2.0, 1.5).continuum, 113.097, 1e-3);
  EXPECT_EQ(neighbourNumber(3, 2.0, 1.5).lattice, 92);
  // SWIFT's 48 neighbours: support * eta = 2.2544.
  EXPECT_NEAR(neighbourNumber(3, 2.0, 1.1272).continuum, 48.0, 0.05);
  // The lattice count approaches the continuum as the support grows.
  const NeighbourNumber wide = neighbourNumber(3, 2.0, 6.0);
  EXPECT_NEAR(static_cast<double>(wide.lattice) / wide.continuum, 1.0, 0.02);  // 7122 / 7238
}
