#include "physics/crksph/CrkHydro.hpp"
#include "framework/module/PairLoop.hpp"

#include <algorithm>
#include <cmath>

#include "framework/scene/Scene.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/HydroSweep.hpp"
#include "physics/common/RkVelocityGradient.hpp"
#include "physics/crksph/CrkPairPhysics.hpp"

namespace pecm {

template <int D>
CrkHydro<D>::CrkHydro(const RunSetup<D>& setup) {
  const auto options = setup.scene.root.optionalTable("crksph");
  if (options) {
    cl_ = options->positive("cl", 2.0, /*allowZero=*/true);
    cq_ = options->positive("cq", 1.0, /*allowZero=*/true);
    splitWidth_ = options->positive("split_width", splitWidth_, /*allowZero=*/true);
    splitOfSmaller_ = options->choice("split_scale", "sum", {"sum", "smaller"}) == "smaller";
    energyWeighted_ = options->choice("work_split", "energy-weighted",
                                      {"equal", "energy-weighted"}) == "energy-weighted";
    pairState_ = readPairState(options);
    reconstruct_ = options->choice("reconstruction", "none", {"none", "limited"}) == "limited";
  }
  summation_ = setup.requirements.densitySummation;
  etaCrit_ = 1.0 / setup.scene.hOverDx;
  etaFold_ = 0.2 * etaCrit_;
}

template <int D>
void CrkHydro<D>::evaluate(StageContext<D>& s) {
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        rk_.template compute<K>(s, s.volumes());
        rk_.extendToGhosts(s);
        if (reconstruct_) rkVelocityGradient<K>(s, rk_, gradV_);
        sweep<K>(s);
      },
      s.kernel);
}

template <int D>
template <class K>
void CrkHydro<D>::sweep(StageContext<D>& s) {
  constexpr double kEps2 = 0.01;
  const double* V = s.ghosts->volumeAll();
  stableStep_ = hydroSweep(s, summation_, [&](std::size_t i) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], hi = s.h[i];
    const double massI = s.m[i];
    double drho = 0.0, work = 0.0, muMax = 0.0;
    Vec<D> force = Vec<D>::Zero();
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const std::size_t j = static_cast<std::size_t>(pair.j);
      const Vec<D>& xij = pair.xij;
      const double W = kernelValue<K, D>(pair.r, pair.hij);
      const Vec<D> gradW = kernelGradient<K>(pair);
      // grad_i W^R_ij, and grad_j W^R_ji (x_ji = -x_ij, grad_j W_ji = -grad_i W_ij).
      const Vec<D> gi = rk_.gradient(i, xij, W, gradW);
      const Vec<D> gj = rk_.gradient(j, Vec<D>(-xij), W, Vec<D>(-gradW));
      const Vec<D> vij = vi - s.velocity(pair.j);
      if (usesRiemann(pairState_, s.matter[i], s.matter[j])) {
        // Each side receives the work of the contact pressure on its own motion relative to
        // v*, v_ij -> 2 (v_i - v*) in the mass equation.
        const RiemannPairState<D> star = acousticPairState<D>(
            xij, pair.r, vi, s.velocity(pair.j), pi, s.p[j], rhoi * ci, s.density(pair.j) * s.c[j]);
        const Vec<D> Fij = crkRiemannForce<D>(V[i], V[j], star.p, gi, gj);
        force += Fij;
        work -= Fij.dot(vi - star.v);
        drho += V[j] * 2.0 * (vi - star.v).dot(gi);
        return;
      }
      const double hj = s.h[j];
      const double vx = reconstruct_
                            ? crkReconstructedApproach<D>(vij, xij, gradV_[i], gradV_[j], pair.r,
                                                          hi, hj, etaCrit_, etaFold_)
                            : vij.dot(xij);
      const CrkViscosityTerm qi = crkSideViscosity(vx, pair.r2, hi, ci, rhoi, cl_, cq_, kEps2);
      const CrkViscosityTerm qj =
          crkSideViscosity(vx, pair.r2, hj, s.c[j], s.density(pair.j), cl_, cq_, kEps2);
      muMax = std::max(muMax, std::abs(qi.mu));
      const Vec<D> Fij = crkPairForce<D>(V[i], V[j], pi, s.p[j], qi.q, qj.q, gi, gj);
      force += Fij;
      const double pairWork = -Fij.dot(vij);
      work += (energyWeighted_ ? crkWorkShare(massI, s.m[j], s.e[i], s.energy(pair.j), pairWork,
                                              splitWidth_, splitOfSmaller_)
                               : 0.5) *
              pairWork;
      drho += V[j] * vij.dot(gi);
    });
    OwnerRates<D> r;
    r.drho = rhoi * drho;
    r.de = work / massI;
    r.dv = force / massI;
    r.signal = monaghanSignalSpeed(ci, cl_, cq_, muMax);
    return r;
  });
}

template class CrkHydro<1>;
template class CrkHydro<2>;
template class CrkHydro<3>;

}  // namespace pecm
