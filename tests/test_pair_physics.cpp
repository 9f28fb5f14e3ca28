// The pair interactions on their own (after SWIFT's tests/testInteractions.c): each named pair
// function on a pair (i, j) and on the swapped pair (j, i), with the plain kernel gradient
// (grad_j W_ji = -grad_i W_ij): the symmetries of the pair means, the conservation of the
// pair's momentum and total energy where the equations promise it (to round-off), the
// direction of the heat flux, and the value on a hand-computed pair.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "framework/kernels/Kernels.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"
#include "physics/common/ArtificialViscosity.hpp"
#include "physics/crksph/CrkPairPhysics.hpp"
#include "physics/pecm/PecmPairPhysics.hpp"
#include "physics/sph/SphPairPhysics.hpp"

using namespace pecm;

namespace {

constexpr int D = 3;
using V3 = Vec<D>;

// One particle's state.
struct Particle {
  V3 x, v;
  double m, rho, p, c, h, e;
  double V() const { return m / rho; }
};

// A random pair inside each other's support, with states of very different scales (a heavy
// metal against a light gas).
struct RandomPair {
  Particle i, j;
  V3 xij, gradW;  // x_i - x_j, grad_i W(r_ij, h_ij)
  double r2, r, hij;
  explicit RandomPair(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 1.5);
    auto particle = [&](double rho, double p) {
      Particle a;
      a.x = V3(u(rng), u(rng), u(rng)) * 1e-3;
      a.v = V3(u(rng), u(rng), u(rng)) * 3000.0;
      a.rho = rho * pos(rng);
      a.m = a.rho * 1e-9 * pos(rng);
      a.p = p * pos(rng);
      a.c = 1000.0 * pos(rng);
      a.h = 1.5e-3 * pos(rng);
      a.e = 1e6 * pos(rng);
      return a;
    };
    i = particle(15750.0, 2e10);
    j = particle(2.0, 1e5);
    xij = i.x - j.x;
    r2 = xij.squaredNorm();
    r = std::sqrt(r2);
    hij = 0.5 * (i.h + j.h);
    gradW = (kernelDerivative<CubicSplineKernel, D>(r, hij) / r) * xij;
  }
};

SphOwner owner(const Particle& a) {
  return SphOwner::of(a.p, a.rho);
}
SphNeighbour neighbour(const Particle& a) {
  return {a.m, a.V(), a.m * a.p / (a.rho * a.rho), a.V() * a.p};
}

// |a + b| relative to the larger of |a|, |b|.
double relativeSum(double a, double b) {
  return std::abs(a + b) / std::max(std::abs(a), std::abs(b));
}
double relativeSum(const V3& a, const V3& b) {
  return (a + b).norm() / std::max(a.norm(), b.norm());
}

}  // namespace

TEST(PairPhysics, MonaghanViscosityOfAHandComputedPair) {
  // v_ij . x_ij = -2, r^2 = 1, h = 1, eps = 0.01: mu = -2 / 1.01; c = 3, rho = 4,
  // alpha = 1, beta = 2: Pi = (3 * 2/1.01 + 2 * 4/1.01^2) / 4.
  const double mu = -2.0 / 1.01;
  const ViscosityTerm q = monaghanViscosity(-2.0, 1.0, 1.0, 3.0, 4.0, 1.0, 2.0, 0.01);
  EXPECT_DOUBLE_EQ(q.mu, mu);
  EXPECT_DOUBLE_EQ(q.pi, (-3.0 * mu + 2.0 * mu * mu) / 4.0);
  // PECM's viscous pressure is the same bracket times rho_ij.
  EXPECT_DOUBLE_EQ(pecmViscousPressure(-2.0, 1.0, 1.0, 3.0, 4.0, 1.0, 2.0, 0.01).pi,
                   (-3.0 * mu + 2.0 * mu * mu) * 4.0);
  // A receding pair has none.
  EXPECT_EQ(monaghanViscosity(2.0, 1.0, 1.0, 3.0, 4.0, 1.0, 2.0, 0.01).pi, 0.0);
  EXPECT_EQ(pecmViscousPressure(0.0, 1.0, 1.0, 3.0, 4.0, 1.0, 2.0, 0.01).pi, 0.0);
}

TEST(PairPhysics, SymmetricSphPairConservesMomentumAndEnergy) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomPair t(seed);
    for (SphEnergyForm energy : {SphEnergyForm::Symmetric, SphEnergyForm::OwnPressure}) {
      SphPairForms forms;
      forms.energy = energy;
      const V3 vij = t.i.v - t.j.v;
      const double Pi = monaghanViscosity(vij.dot(t.xij), t.r2, t.hij, 0.5 * (t.i.c + t.j.c),
                                          0.5 * (t.i.rho + t.j.rho), 1.0, 2.0, 0.01)
                            .pi;
      const auto a = sphMeanPair<D>(forms, owner(t.i), neighbour(t.j), vij, t.gradW, Pi);
      const auto b = sphMeanPair<D>(forms, owner(t.j), neighbour(t.i), V3(-vij), V3(-t.gradW), Pi);
      // Momentum: m_i dv_i + m_j dv_j = 0.
      EXPECT_LT(relativeSum(V3(t.i.m * a.dv), V3(t.j.m * b.dv)), 1e-14) << seed;
      // Total energy: m_i (de_i + v_i . dv_i) + m_j (de_j + v_j . dv_j) = 0.
      const double internal = t.i.m * a.de + t.j.m * b.de;
      const double kinetic = t.i.m * t.i.v.dot(a.dv) + t.j.m * t.j.v.dot(b.dv);
      EXPECT_LT(relativeSum(internal, kinetic), 1e-12) << seed;
      // Continuity by mass: drho_i = m_j v_ij . g.
      EXPECT_DOUBLE_EQ(a.drho, t.j.m * vij.dot(t.gradW));
    }
  }
}

TEST(PairPhysics, DifferenceSphPairIsTheOwnersPressureGradient) {
  // The difference form sees p_j - p_i only: a pair at equal pressure exerts no force, and the
  // force of a pressure difference is -V_j (p_j - p_i) / rho_i g.
  const RandomPair t(3);
  SphPairForms forms;
  forms.differenceMomentum = true;
  forms.energy = SphEnergyForm::Difference;
  Particle j = t.j;
  j.p = t.i.p;
  const V3 vij = t.i.v - j.v;
  EXPECT_LT(sphMeanPair<D>(forms, owner(t.i), neighbour(j), vij, t.gradW, 0.0).dv.norm(),
            1e-12 * t.i.p / t.i.rho * t.gradW.norm() * j.V());
  const auto a = sphMeanPair<D>(forms, owner(t.i), neighbour(t.j), vij, t.gradW, 0.0);
  const V3 expected = -(t.j.V() * (t.j.p - t.i.p) / t.i.rho) * t.gradW;
  EXPECT_LT((a.dv - expected).norm(), 1e-13 * expected.norm());
  EXPECT_NEAR(a.de, t.j.V() * t.i.p / t.i.rho * vij.dot(t.gradW), 1e-13 * std::abs(a.de));
}

TEST(PairPhysics, RiemannSphPairConservesMomentumAndEnergy) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomPair t(seed);
    const SphPairForms forms;  // symmetric
    const auto sij = acousticPairState<D>(t.xij, t.r, t.i.v, t.j.v, t.i.p, t.j.p, t.i.rho * t.i.c,
                                          t.j.rho * t.j.c);
    const auto sji = acousticPairState<D>(V3(-t.xij), t.r, t.j.v, t.i.v, t.j.p, t.i.p,
                                          t.j.rho * t.j.c, t.i.rho * t.i.c);
    // The pair state does not depend on which particle is the owner.
    EXPECT_NEAR(sij.p, sji.p, 1e-12 * std::abs(sij.p)) << seed;
    EXPECT_LT((sij.v - sji.v).norm(), 1e-12 * sij.v.norm()) << seed;
    const auto a = sphRiemannPair<D>(forms, owner(t.i), neighbour(t.j), t.i.v, sij, t.gradW);
    const auto b = sphRiemannPair<D>(forms, owner(t.j), neighbour(t.i), t.j.v, sji, V3(-t.gradW));
    EXPECT_LT(relativeSum(V3(t.i.m * a.dv), V3(t.j.m * b.dv)), 1e-12) << seed;
    const double internal = t.i.m * a.de + t.j.m * b.de;
    const double kinetic = t.i.m * t.i.v.dot(a.dv) + t.j.m * t.j.v.dot(b.dv);
    EXPECT_LT(relativeSum(internal, kinetic), 1e-10) << seed;
  }
}

TEST(PairPhysics, AcousticStateOfAHandComputedContact) {
  // 1D contact along x: i on the left at rest with p = 3, j on the right at rest with p = 1,
  // Z_i = 1, Z_j = 3: U* = -(1 - 3) / 4 = 0.5, P* = (3 * 3 + 1 * 1) / 4 = 2.5.
  const Vec<1> xij(-1.0);
  const auto star = acousticPairState<1>(xij, 1.0, Vec<1>(0.0), Vec<1>(0.0), 3.0, 1.0, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(star.p, 2.5);
  EXPECT_DOUBLE_EQ(star.v[0], 0.5);
  // An approaching pair adds Z_i Z_j (u_i - u_j) / (Z_i + Z_j) to P*.
  const auto hit = acousticPairState<1>(xij, 1.0, Vec<1>(1.0), Vec<1>(-1.0), 3.0, 1.0, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(hit.p, 2.5 + 3.0 * 2.0 / 4.0);
}

TEST(PairPhysics, HeatFluxIsAntisymmetricAndFlowsFromHotToCold) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomPair t(seed);
    const double zeta = 0.5 * (heatDiffusivity(t.i.h, t.i.c, -3.0, 0.1, 0.2) +
                               heatDiffusivity(t.j.h, t.j.c, 1.0, 0.1, 0.2));
    const double rhoij = 0.5 * (t.i.rho + t.j.rho);
    const double xg = t.xij.dot(t.gradW);  // the same for (j, i): (-x) . (-g)
    // SPH: de_i += m_j heatFluxTerm.
    const double di = t.j.m * heatFluxTerm(zeta, rhoij, t.r2, t.hij, 0.01, xg, t.i.e, t.j.e);
    const double dj = t.i.m * heatFluxTerm(zeta, rhoij, t.r2, t.hij, 0.01, xg, t.j.e, t.i.e);
    EXPECT_LT(relativeSum(t.i.m * di, t.j.m * dj), 1e-14) << seed;
    EXPECT_EQ(di<0.0, t.i.e> t.j.e) << seed;  // the hotter one cools
    // PECM: de_i += b_j H_ij . g / rho_i, with the kernel gradient.
    const double pi =
        t.j.V() * pecmHeatFlux(zeta, rhoij, t.r2, t.hij, 0.01, xg, t.i.e, t.j.e) / t.i.rho;
    const double pj =
        t.i.V() * pecmHeatFlux(zeta, rhoij, t.r2, t.hij, 0.01, xg, t.j.e, t.i.e) / t.j.rho;
    EXPECT_LT(relativeSum(t.i.m * pi, t.j.m * pj), 1e-14) << seed;
    EXPECT_EQ(pi<0.0, t.i.e> t.j.e) << seed;
  }
  // A hand-computed SPH pair: zeta = 1, rho = 2, r^2 = 1, h = 1, eta = 0 (x . g = -1), e_i - e_j
  // = 3: 2 * 1 / (2 * 1) * (-1) * 3 = -3.
  EXPECT_DOUBLE_EQ(heatFluxTerm(1.0, 2.0, 1.0, 1.0, 0.0, -1.0, 4.0, 1.0), -3.0);
}

TEST(PairPhysics, PecmVelocityAdjustmentIsSymmetricAndVanishesWithoutSound) {
  const RandomPair t(5);
  const double cij = 0.5 * (t.i.c + t.j.c), rhoij = 0.5 * (t.i.rho + t.j.rho);
  const V3 a = velocityAdjustment<D>(t.xij, t.r2, t.hij, t.i.p, t.j.p, cij, rhoij, 0.5, 0.01);
  const V3 b = velocityAdjustment<D>(V3(-t.xij), t.r2, t.hij, t.j.p, t.i.p, cij, rhoij, 0.5, 0.01);
  EXPECT_LT((a - b).norm(), 1e-15 * a.norm());
  // Phi points from the higher pressure to the lower one (i has the higher here): along x_ij.
  EXPECT_GT(a.dot(t.xij), 0.0);
  EXPECT_EQ(velocityAdjustment<D>(t.xij, t.r2, t.hij, t.i.p, t.j.p, 0.0, rhoij, 0.5, 0.01).norm(),
            0.0);
  // Hand-computed in 1D: delta = 0.5, h = 2, x = 1, p_i - p_j = 4, theta = 0, c = 1, rho = 2:
  // 0.5 * 2 * 4 / (1 * 1 * 2) = 2.
  EXPECT_DOUBLE_EQ(velocityAdjustment<1>(Vec<1>(1.0), 1.0, 2.0, 5.0, 1.0, 1.0, 2.0, 0.5, 0.0)[0],
                   2.0);
  // The mean pair adds it to v_ij and the viscous pressure to p_j.
  const ModularizingFactors f;
  const V3 vij = t.i.v - t.j.v;
  const auto q = pecmMeanPair<D>(vij, t.xij, t.r2, t.hij, t.i.p, t.j.p, cij, rhoij, f, 0.0, true,
                                 vij.dot(t.xij));
  EXPECT_LT((q.u - (vij + a)).norm(), 1e-12 * q.u.norm());
  const double Pi = pecmViscousPressure(vij.dot(t.xij), t.r2, t.hij, cij, rhoij, 1.0, 2.0, 0.01).pi;
  EXPECT_DOUBLE_EQ(q.pressure, t.j.p + Pi);
  EXPECT_DOUBLE_EQ(q.viscousWork, 0.5 * Pi);
}

TEST(PairPhysics, CrkPairForceIsAntisymmetricAndItsWorkSplitConservesEnergy) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomPair t(seed);
    // Any two gradients stand for grad_i W^R_ij and grad_j W^R_ji.
    const V3 gi = t.gradW * 1.1 + V3(0.0, 0.1, 0.0) * t.gradW.norm();
    const V3 gj = -t.gradW * 0.9;
    const V3 vij = t.i.v - t.j.v;
    const double vx = vij.dot(t.xij);
    const auto Qi = crkSideViscosity(vx, t.r2, t.i.h, t.i.c, t.i.rho, 2.0, 1.0, 0.01);
    const auto Qj = crkSideViscosity(vx, t.r2, t.j.h, t.j.c, t.j.rho, 2.0, 1.0, 0.01);
    const V3 Fij = crkPairForce<D>(t.i.V(), t.j.V(), t.i.p, t.j.p, Qi.q, Qj.q, gi, gj);
    const V3 Fji = crkPairForce<D>(t.j.V(), t.i.V(), t.j.p, t.i.p, Qj.q, Qi.q, gj, gi);
    EXPECT_LT(relativeSum(Fij, Fji), 1e-15) << seed;
    // The work -F_ij . v_ij split f_ij + f_ji = 1: the internal energy gained is the kinetic
    // energy lost, m_i de_i + m_j de_j = -(v_i . F_ij + v_j . F_ji).
    const double work = -Fij.dot(vij);
    for (bool ofSmaller : {false, true}) {
      const double fij = crkWorkShare(t.i.m, t.j.m, t.i.e, t.j.e, work, 0.1, ofSmaller);
      const double fji = crkWorkShare(t.j.m, t.i.m, t.j.e, t.i.e, work, 0.1, ofSmaller);
      EXPECT_NEAR(fij + fji, 1.0, 1e-14) << seed;
      const double internal = fij * work + fji * work;
      EXPECT_LT(relativeSum(internal, t.i.v.dot(Fij) + t.j.v.dot(Fji)), 1e-12) << seed;
    }
    // The Riemann force likewise.
    EXPECT_LT(relativeSum(crkRiemannForce<D>(t.i.V(), t.j.V(), 2.0, gi, gj),
                          crkRiemannForce<D>(t.j.V(), t.i.V(), 2.0, gj, gi)),
              1e-15);
  }
  // Equal energies: the split goes by mass; heating goes to the colder particle.
  EXPECT_DOUBLE_EQ(crkWorkShare(1.0, 3.0, 5.0, 5.0, 1.0, 0.1, false), 0.25);
  EXPECT_GT(crkWorkShare(1.0, 1.0, 1.0, 100.0, 1.0, 0.1, false), 0.9);
  // A receding pair has no viscosity on either side.
  EXPECT_EQ(crkSideViscosity(1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 1.0, 0.01).q, 0.0);
}
