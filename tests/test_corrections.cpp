// Kernel corrections on jittered clouds in 1D, 2D and 3D: the reproducing kernel (orders 0, 1,
// 2; volume and mass weights) reproduces constant, linear and quadratic fields and their
// gradients to round-off, near the cloud's edges too, where the plain SPH gradient fails; the
// mass-weighted (PECM) correction satisfies its moment conditions across a 100:1 density jump.
#include <gtest/gtest.h>

#include <random>

#include "framework/neighbors/NeighborList.hpp"
#include "physics/common/ReproducingKernel.hpp"
#include "physics/msph/MsphCorrection.hpp"

using namespace pecm;

namespace {

template <int D>
struct Cloud {
  std::size_t n = 0;
  std::vector<double> x, v, rho, e, m, h, p, c;
  std::vector<std::int32_t> matter;
  GhostSet<D> ghosts;
  NeighborList<D> list;
  StageContext<D> s;

  // A jittered lattice of `side` points per axis on [0, 1]^D; density rhoLeft for x < 0.5 and
  // rhoRight beyond, volumes dx^D, h = 1.5 dx.
  Cloud(int side, double jitter, double rhoLeft, double rhoRight, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    const double dx = 1.0 / side;
    n = 1;
    for (int a = 0; a < D; ++a) n *= static_cast<std::size_t>(side);
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t rest = k;
      for (int a = 0; a < D; ++a) {
        x.push_back((static_cast<double>(rest % side) + 0.5 + u(rng)) * dx);
        rest /= side;
      }
      const double r = x[D * k] < 0.5 ? rhoLeft : rhoRight;
      rho.push_back(r);
      m.push_back(r * std::pow(dx, D));
      h.push_back(1.5 * dx);
    }
    v.assign(D * n, 0.0);
    e.assign(n, 1.0);
    p.assign(n, 1.0);
    c.assign(n, 1.0);
    matter.assign(n, 0);
    list.build(x, n, n, 2.0 * 1.5 * dx, 0.0);
    s.n = s.nAll = n;
    s.x = x.data();
    s.v = v.data();
    s.rho = rho.data();
    s.e = e.data();
    s.m = m.data();
    s.h = h.data();
    s.p = p.data();
    s.c = c.data();
    s.matter = matter.data();
    s.ghosts = &ghosts;
    s.neighbors = &list;
    s.kernel = CubicSplineKernel{};
    refresh();
  }
  // The pair loops read every particle j through the ghost set's real-then-ghost copy.
  void refresh() {
    ghosts.update(x.data(), v.data(), rho.data(), e.data(), n);
    ghosts.updateVolumes(m.data());
  }
  std::vector<double> volumes() const {
    std::vector<double> V(n);
    for (std::size_t i = 0; i < n; ++i) V[i] = m[i] / rho[i];
    return V;
  }
};

// A polynomial field of degree `degree` and its gradient.
template <int D>
double field(const Vec<D>& x, int degree) {
  double f = 0.7;
  for (int a = 0; a < D; ++a) f += (0.3 + a) * x[a];
  if (degree >= 2) {
    for (int a = 0; a < D; ++a) f += (1.1 - 0.4 * a) * x[a] * x[(a + 1) % D];
  }
  return degree == 0 ? 0.7 : f;
}
template <int D>
Vec<D> fieldGradient(const Vec<D>& x, int degree) {
  Vec<D> g = Vec<D>::Zero();
  if (degree == 0) return g;
  for (int a = 0; a < D; ++a) g[a] = 0.3 + a;
  if (degree >= 2) {
    for (int a = 0; a < D; ++a) {
      const int b = (a + 1) % D;
      g[a] += (1.1 - 0.4 * a) * x[b];
      g[b] += (1.1 - 0.4 * a) * x[a];
    }
  }
  return g;
}

struct Errors {
  double value = 0.0, gradient = 0.0, sphGradientEdge = 0.0;
};

template <int D, int Order>
Errors reproduce(const Cloud<D>& cloud, const std::vector<double>& w, int degree) {
  ReproducingKernel<D, Order> rk;
  rk.template compute<CubicSplineKernel>(cloud.s, w);
  EXPECT_EQ(rk.fallbacks(), 0);
  Errors err;
  const auto& s = cloud.s;
  for (std::size_t i = 0; i < cloud.n; ++i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double Wii = kernelValue<CubicSplineKernel, D>(0.0, s.h[i]);
    double f = w[i] * field<D>(xi, degree) * rk.value(i, Vec<D>::Zero(), Wii);
    Vec<D> g = w[i] * field<D>(xi, degree) * rk.selfGradient(i, Wii);
    Vec<D> sph = Vec<D>::Zero();
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<D> xj = s.position(j);
      const Vec<D> xij = xi - xj;
      const double r = xij.norm();
      const double hij = 0.5 * (s.h[i] + s.h[j]);
      if (r >= 2.0 * hij) continue;
      const double W = kernelValue<CubicSplineKernel, D>(r, hij);
      const Vec<D> gradW = (kernelDerivative<CubicSplineKernel, D>(r, hij) / r) * xij;
      const double fj = field<D>(xj, degree);
      f += w[j] * fj * rk.value(i, xij, W);
      g += w[j] * fj * rk.gradient(i, xij, W, gradW);
      sph += cloud.m[j] / cloud.rho[j] * (fj - field<D>(xi, degree)) * gradW;
    }
    err.value = std::max(err.value, std::abs(f - field<D>(xi, degree)));
    err.gradient = std::max(err.gradient, (g - fieldGradient<D>(xi, degree)).norm());
    err.sphGradientEdge =
        std::max(err.sphGradientEdge, (sph - fieldGradient<D>(xi, degree)).norm());
  }
  return err;
}

template <int D>
void checkReproduction(int side) {
  Cloud<D> cloud(side, 0.2, 1.0, 1.0, 7 + D);
  const auto V = cloud.volumes();
  for (int degree = 0; degree <= 1; ++degree) {
    const Errors e1 = reproduce<D, 1>(cloud, V, degree);
    EXPECT_LT(e1.value, 1e-11) << "order 1, degree " << degree;
    EXPECT_LT(e1.gradient, 1e-9) << "order 1, degree " << degree;
  }
  const Errors e0 = reproduce<D, 0>(cloud, V, 0);
  EXPECT_LT(e0.value, 1e-12);
  EXPECT_LT(e0.gradient, 1e-9);
  const Errors e2 = reproduce<D, 2>(cloud, V, 2);
  EXPECT_LT(e2.value, 1e-10);
  EXPECT_LT(e2.gradient, 1e-8);
  // Plain SPH's difference gradient of a linear field is off at the cloud's edges.
  const Errors linear = reproduce<D, 1>(cloud, V, 1);
  EXPECT_GT(linear.sphGradientEdge, 0.1);
}

// Mirror ghosts take their sources' coefficients with the basis terms odd in the mirror axis
// flipped (ReproducingKernel::extendToGhosts): at order 2 in 2D and 3D (the cross terms
// x_a x_b among them) they must equal the coefficients computed for real particles placed
// at the mirror images. Mass weights that vary across the cloud make every term non-zero.
template <int D>
void checkMirrorCoefficients() {
  std::mt19937 rng(11 + D);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const int side = D == 2 ? 12 : 6;
  const double dx = 1.0 / side;
  std::size_t n = 1;
  for (int a = 0; a < D; ++a) n *= static_cast<std::size_t>(side);
  std::vector<double> x;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t rest = k;
    for (int a = 0; a < D; ++a) {
      x.push_back((static_cast<double>(rest % side) + 0.5 + u(rng)) * dx);
      rest /= side;
    }
  }
  // Both clouds hold the n points and then their images across x_0 = 0.
  std::vector<double> both = x, m, h;
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < D; ++a) both.push_back(a == 0 ? -x[D * k] : x[D * k + a]);
  }
  for (std::size_t k = 0; k < 2 * n; ++k) {
    m.push_back((1.0 + 0.5 * both[D * k + 1]) * std::pow(dx, D));
    h.push_back(1.5 * dx);
  }
  std::vector<double> v(D * 2 * n, 0.0), rho(2 * n, 1.0), e(2 * n, 1.0);
  auto context = [&](std::size_t owners, GhostSet<D>& ghosts, NeighborList<D>& list) {
    ghosts.update(both.data(), v.data(), rho.data(), e.data(), owners);
    ghosts.updateVolumes(m.data());
    list.build({ghosts.xAll(), D * 2 * n}, owners, 2 * n, 2.0 * 1.5 * dx, 0.0);
    StageContext<D> s;
    s.n = owners;
    s.nAll = 2 * n;
    s.x = both.data();
    s.h = h.data();
    s.m = m.data();
    s.ghosts = &ghosts;
    s.neighbors = &list;
    s.kernel = CubicSplineKernel{};
    return s;
  };
  GhostSet<D> none, images;
  for (std::size_t k = 0; k < n; ++k) images.add({static_cast<Index>(k), 0, -1.0, 0.0});
  NeighborList<D> allReal, withGhosts;
  const StageContext<D> real = context(2 * n, none, allReal);
  const StageContext<D> mirrored = context(n, images, withGhosts);
  ReproducingKernel<D, 2> direct, extended;
  direct.template compute<CubicSplineKernel>(real, m);
  extended.template compute<CubicSplineKernel>(mirrored, m);
  extended.extendToGhosts(mirrored);
  double scale = 0.0, worst = 0.0;
  for (std::size_t k = n; k < 2 * n; ++k) {
    scale =
        std::max({scale, direct[k].C.cwiseAbs().maxCoeff(), direct[k].dC.cwiseAbs().maxCoeff()});
    worst = std::max({worst, (direct[k].C - extended[k].C).cwiseAbs().maxCoeff(),
                      (direct[k].dC - extended[k].dC).cwiseAbs().maxCoeff()});
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-10 * scale);
}

}  // namespace

TEST(ReproducingKernel, Reproduces1D) {
  checkReproduction<1>(40);
}
TEST(ReproducingKernel, Reproduces2D) {
  checkReproduction<2>(14);
}
TEST(ReproducingKernel, Reproduces3D) {
  checkReproduction<3>(8);
}

TEST(ReproducingKernel, MassWeightedMomentsAcrossADensityJump) {
  // PECM's correction: sum_j m_j C_i P(x_ij) W_ij P(x_ij) = e_1 with masses 100:1 across x = 0.5.
  Cloud<2> cloud(16, 0.2, 100.0, 1.0, 3);
  ReproducingKernel<2, 2> rk;
  rk.compute<CubicSplineKernel>(cloud.s, cloud.m);
  EXPECT_EQ(rk.fallbacks(), 0);
  const auto& s = cloud.s;
  double worst = 0.0;
  for (std::size_t i = 0; i < cloud.n; ++i) {
    const Vec<2> xi = s.position(static_cast<Index>(i));
    const double Wii = kernelValue<CubicSplineKernel, 2>(0.0, s.h[i]);
    using Basis = RkBasis<2, 2>;
    Basis::Vector moments =
        cloud.m[i] * rk.value(i, Vec<2>::Zero(), Wii) * Basis::values(Vec<2>::Zero(), rk[i].h);
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<2> xij = xi - s.position(j);
      const double r = xij.norm();
      if (r >= 2.0 * s.h[i]) continue;
      const double W = kernelValue<CubicSplineKernel, 2>(r, s.h[i]);
      moments += cloud.m[j] * rk.value(i, xij, W) * Basis::values(xij, rk[i].h);
    }
    moments[0] -= 1.0;
    worst = std::max(worst, moments.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(ReproducingKernel, IsolatedParticleFallsBackWithoutNaN) {
  Cloud<1> cloud(20, 0.0, 1.0, 1.0, 1);
  cloud.x[0] = -10.0;  // far from everyone: only its self term
  cloud.list.build(cloud.x, cloud.n, cloud.n, 0.15, 0.0);
  cloud.refresh();
  ReproducingKernel<1, 2> rk;
  rk.compute<CubicSplineKernel>(cloud.s, cloud.volumes());
  EXPECT_EQ(rk.fallbacks(), 2);  // order 2 -> 1 -> 0 for particle 0
  EXPECT_TRUE(rk[0].C.allFinite());
  EXPECT_TRUE(rk[0].dC.allFinite());
}

namespace {

// MSPH's gradient of quadratic fields on a jittered cloud, edges included.
template <int D>
double msphGradientError(int side, int degree) {
  Cloud<D> cloud(side, 0.2, 1.0, 1.0, 11 + D);
  MsphCorrection<D> correction;
  double worst = 0.0;
  correction.template apply<CubicSplineKernel>(cloud.s, [&](const auto& gradient) {
    const auto& s = cloud.s;
    for (std::size_t i = 0; i < cloud.n; ++i) {
      const Vec<D> xi = s.position(static_cast<Index>(i));
      const double Vi = cloud.m[i] / cloud.rho[i];
      Vec<D> g = Vi * field<D>(xi, degree) * gradient.template self<CubicSplineKernel>(i, s.h[i]);
      forEachPair<CubicSplineKernel>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
        const Vec<D> grad =
            gradient.template pair<CubicSplineKernel>(i, pair.xij, pair.r, pair.hij, Vec<D>());
        g += cloud.m[pair.j] / cloud.rho[pair.j] * field<D>(s.position(pair.j), degree) * grad;
      });
      worst = std::max(worst, (g - fieldGradient<D>(xi, degree)).norm());
    }
  });
  EXPECT_EQ(correction.fallbacks(), 0);
  return worst;
}

}  // namespace

TEST(Msph, ReproducesQuadraticGradients) {
  for (int degree : {0, 1, 2}) {
    EXPECT_LT(msphGradientError<1>(40, degree), 1e-8) << degree;
    EXPECT_LT(msphGradientError<2>(14, degree), 1e-8) << degree;
    EXPECT_LT(msphGradientError<3>(8, degree), 1e-7) << degree;
  }
}

// The moment tables: every entry of P(y) P(y)^T and of its derivative d/dx_g is the monomial
// (and monomial derivative) that RkMoments assembles, for a point y off every axis.
template <int D, int Order>
void expectMomentsMatchBasis() {
  using Basis = RkBasis<D, Order>;
  using Moments = RkMoments<D, Order>;
  using Matrix = Eigen::Matrix<double, Basis::K, Basis::K>;
  Vec<D> x;
  for (int a = 0; a < D; ++a) x[a] = 0.37 - 0.21 * a;
  const double h = 0.8;
  std::array<double, Moments::Q> q;
  std::array<std::array<double, Moments::Q>, D> dq;
  Moments::values(x, h, q, dq);
  Matrix M;
  std::array<Matrix, D> dM;
  Moments::assemble(q, dq, M, dM);
  const auto P = Basis::values(x, h);
  const auto dP = Basis::gradients(x, h);
  EXPECT_LT((M - P * P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  for (int g = 0; g < D; ++g) {
    const Matrix expected = dP.col(g) * P.transpose() + P * dP.col(g).transpose();
    EXPECT_LT((dM[g] - expected).cwiseAbs().maxCoeff(), 1e-15) << "axis " << g;
  }
}

TEST(RkMoments, DistinctMonomialsAssembleTheMomentMatrix) {
  EXPECT_EQ((RkMoments<1, 2>::Q), 5);
  EXPECT_EQ((RkMoments<2, 2>::Q), 15);
  EXPECT_EQ((RkMoments<3, 2>::Q), 35);
  EXPECT_EQ((RkMoments<3, 1>::Q), 10);
  expectMomentsMatchBasis<1, 1>();
  expectMomentsMatchBasis<1, 2>();
  expectMomentsMatchBasis<2, 1>();
  expectMomentsMatchBasis<2, 2>();
  expectMomentsMatchBasis<3, 1>();
  expectMomentsMatchBasis<3, 2>();
}

TEST(ReproducingKernel, MirrorGhostsTakeFlippedCoefficients2D) {
  checkMirrorCoefficients<2>();
}
TEST(ReproducingKernel, MirrorGhostsTakeFlippedCoefficients3D) {
  checkMirrorCoefficients<3>();
}
