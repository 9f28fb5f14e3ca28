#include "physics/gsph/GsphHydro.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Parallel.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/HydroSweep.hpp"
#include "physics/common/TwoKernelPair.hpp"
#include "physics/crksph/CrkPairPhysics.hpp"
#include "physics/cspm/CspmCorrection.hpp"
#include "physics/gradh/GradhDensity.hpp"

namespace pecm {

template <int D>
GsphHydro<D>::GsphHydro(const RunSetup<D>& setup) {
  if (const auto o = setup.scene.root.optionalTable("gsph")) {
    solver_ = o->choice("riemann", "hllc", {"hllc", "acoustic"}) == "hllc" ? GsphSolver::Hllc
                                                                           : GsphSolver::Acoustic;
    const std::string limiter = o->choice("limiter", "minmod", {"minmod", "van-leer", "none"});
    limiter_ = limiter == "van-leer" ? GsphLimiter::VanLeer
               : limiter == "minmod" ? GsphLimiter::Minmod
                                     : GsphLimiter::None;
    energyWeighted_ = o->choice("work_split", "energy-weighted", {"energy-weighted", "contact"}) ==
                      "energy-weighted";
  }
  omega_ = setup.fields->at(GradhDensity<D>::kOmegaField, kName);
}

template <int D>
FieldSet GsphHydro<D>::reads() const {
  return {Field::Position, Field::Velocity,   Field::Density, Field::Energy,
          Field::Pressure, Field::SoundSpeed, omega_};
}

template <int D>
void GsphHydro<D>::evaluate(StageContext<D>& s) {
  B_.resize(s.nAll);
  const double* omega = s.field(omega_);
  const std::span<const double> volumes = s.volumes();
  for (std::size_t j = 0; j < s.nAll; ++j) B_[j] = volumes[j] * volumes[j] / omega[j];
  std::visit(
      [&](auto k) {
        if (limiter_ != GsphLimiter::None) gradients<decltype(k)>(s);
        sweep<decltype(k)>(s);
      },
      s.kernel);
}

template <int D>
template <class K>
void GsphHydro<D>::gradients(const StageContext<D>& s) {
  using Matrix = Eigen::Matrix<double, D, D>;
  const std::size_t n = s.n;
  gradP_.assign(D * s.nAll, 0.0);
  gradV_.assign(D * D * s.nAll, 0.0);
  const std::span<const double> volumes = s.volumes();
  constexpr double support = K::kSupport;
  long singular = 0;
  parallelFor(n, [&](std::size_t i) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double hi = s.h[i];
    const double pi = s.p[i];
    const double reach2 = support * support * hi * hi;
    Matrix A = Matrix::Zero(), Bv = Matrix::Zero();
    Vec<D> bP = Vec<D>::Zero();
    for (Index j : s.neighbors->neighbors(i)) {
      const Vec<D> xji = s.position(j) - xi;
      const double r2 = xji.squaredNorm();
      if (r2 >= reach2 || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      const std::size_t k = static_cast<std::size_t>(j);
      // grad_i W(r_ij, h_i) = F x_ij / r = -F x_ji / r.
      const Vec<D> g = (-volumes[k] * kernelDerivative<K, D>(r, hi) / r) * xji;
      A += g * xji.transpose();
      bP += (s.p[k] - pi) * g;
      Bv += g * (s.velocity(j) - vi).transpose();
    }
    Matrix inv = Matrix::Zero();
    if (!invertCorrection<D>(A, inv)) {
#pragma omp atomic
      ++singular;
      return;  // zero gradients: first order
    }
    Eigen::Map<Vec<D>>(gradP_.data() + D * i) = inv * bP;
    // (inv Bv)(b, a) = d v_a / d x_b; stored row-major as G(a, b).
    Eigen::Map<Eigen::Matrix<double, D, D, Eigen::RowMajor>>(gradV_.data() + D * D * i) =
        (inv * Bv).transpose();
  });
  estimates_ += static_cast<long>(n);
  singular_ += singular;
  s.ghosts->copyGradientToGhosts(gradP_.data(), n);
  s.ghosts->copyTensorToGhosts(gradV_.data(), n);
}

template <int D>
template <class K>
void GsphHydro<D>::sweep(StageContext<D>& s) {
  const GsphSolver solver = solver_;
  const GsphLimiter limiter = limiter_;
  const bool reconstruct = limiter != GsphLimiter::None;
  const bool energyWeighted = energyWeighted_;
  constexpr double kSplitWidth = 0.1;
  // Side k's state reconstructed toward the midpoint, d = (x_other - x_k) / 2 and s the axis
  // from i to j: u = v . s. p and u only: rho and c stay the particle's own (they weigh the
  // waves; a density reconstructed across a contact of ratio 1000 set off the contact's
  // round-off, |v| from 1e-15 to 0.19 within 30 steps, docs/methods.md).
  auto side = [&](const RiemannInput& q, std::size_t k, const Vec<D>& axis, const Vec<D>& d,
                  const RiemannInput& other) {
    if (!reconstruct) return q;
    const Eigen::Map<const Vec<D>> gP(gradP_.data() + D * k);
    const Eigen::Map<const Eigen::Matrix<double, D, D, Eigen::RowMajor>> G(gradV_.data() +
                                                                           D * D * k);
    RiemannInput r = q;
    r.p += limitedIncrement(limiter, gP.dot(d), 0.5 * (other.p - q.p));
    r.u += limitedIncrement(limiter, axis.dot(G * d), 0.5 * (other.u - q.u));
    return r;
  };
  stableStep_ = hydroSweep(s, /*summation=*/true, [&](std::size_t i) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double hi = s.h[i], mi = s.m[i], Bi = B_[i];
    const double rhoI = s.density(ii), pI = s.p[i], cI = s.c[i], eI = s.energy(ii);
    OwnerRates<D> r;
    r.signal = 2.0 * cI;
    TwoKernelPair<D> pair;
    for (Index j : s.neighbors->neighbors(i)) {
      const std::size_t k = static_cast<std::size_t>(j);
      if (!twoKernelPair<K, D>(Vec<D>(xi - s.position(j)), hi, s.h[k], pair)) continue;
      const double rij = pair.r, Fi = pair.Fi, Fj = pair.Fj;
      const Vec<D>& rhat = pair.rhat;
      const Vec<D> axis = -rhat;  // from i to j
      const Vec<D> vj = s.velocity(j);
      const double ui = vi.dot(axis), uj = vj.dot(axis);
      const RiemannInput own{rhoI, ui, pI, cI};
      const RiemannInput other{s.density(j), uj, s.p[k], s.c[k]};
      const Vec<D> d = 0.5 * rij * axis;
      const RiemannStar star =
          orientedStar(solver, side(own, i, axis, d, other), side(other, k, axis, Vec<D>(-d), own),
                       positiveOrientation<D>(axis));
      const double G = gsphGeometry(Bi, Fi, B_[k], Fj);
      const GsphPairRates<D> q = gsphPair<D>(star, G, mi, ui, rhat);
      const double w = (vi - vj).dot(rhat);
      r.dv += q.dv;
      if (energyWeighted) {
        const double work = star.p * G * w;
        r.de += crkWorkShare(mi, s.m[k], eI, s.energy(j), work, kSplitWidth, true) * work / mi;
      } else {
        r.de += q.de;
      }
      r.signal = std::max(r.signal, cI + other.c - std::min(w, 0.0));
    }
    return r;
  });
}

template <int D>
std::string GsphHydro<D>::report() const {
  std::ostringstream s;
  s << singular_ << " of " << estimates_
    << " gradients without a linear estimate (first order there)";
  return s.str();
}

template class GsphHydro<1>;
template class GsphHydro<2>;
template class GsphHydro<3>;

}  // namespace pecm
