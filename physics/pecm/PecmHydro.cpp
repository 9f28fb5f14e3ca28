#include "physics/pecm/PecmHydro.hpp"

#include <algorithm>
#include <cmath>

#include "framework/module/PairLoop.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"
#include "physics/common/HydroSweep.hpp"
#include "physics/common/RkVelocityGradient.hpp"
#include "physics/crksph/CrkPairPhysics.hpp"
#include "physics/pecm/PecmPairPhysics.hpp"

namespace pecm {

template <int D>
PecmHydro<D>::PecmHydro(const RunSetup<D>& setup)
    : reading_(PecmReading::read(setup.method, setup.scene.root.optionalTable(setup.method))),
      factors_(setup.matters) {
  summation_ = setup.requirements.densitySummation;
  etaCrit_ = 1.0 / setup.scene.hOverDx;
  etaFold_ = 0.2 * etaCrit_;
  heat_ = factors_.anyHeatFlux();
  adjust_ = factors_.anyVelocityAdjustment();
}

template <int D>
FieldSet PecmHydro<D>::reads() const {
  FieldSet s{Field::Position, Field::Velocity, Field::Density,
             Field::Energy,   Field::Pressure, Field::SoundSpeed};
  if (heat_) s.add(Field::VelocityDivergence);
  return s;
}

template <int D>
long PecmHydro<D>::fallbacks() const {
  return volume1_.fallbacks() + mass1_.fallbacks() + volume2_.fallbacks() + mass2_.fallbacks();
}

template <int D>
void PecmHydro<D>::evaluate(StageContext<D>& s) {
  if (heat_) factors_.fillHeatDiffusivity(s, zeta_, reading_.heatOnConvergence);
  const std::array<std::span<const double>, 2> weights{s.volumes(),
                                                       std::span<const double>(s.m, s.nAll)};
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        // Under corrections = "per-step" the coefficients of the step's first evaluation are
        // kept through its stages (the ghosts' are taken again: a rebuild may change them).
        const bool compute =
            !reading_.perStepCorrections || correctionsStale_ || correctedOwners_ != s.n;
        correctionsStale_ = false;
        correctedOwners_ = s.n;
        if (reading_.order == 1) {
          if (compute) {
            ReproducingKernel<D, 1>::template computeMany<K, 2>(s, weights, {&volume1_, &mass1_});
          }
          if (reading_.antisymmetricMomentum) mass1_.extendToGhosts(s);  // the reverse pair's C_j
          if (reading_.adjustWork == AdjustWork::Isentropic) volume1_.extendToGhosts(s);
          if (reading_.limitedViscosity) rkVelocityGradient<K>(s, volume1_, gradV_);
          sweep<K, 1>(s, volume1_, mass1_);
        } else {
          if (compute) {
            ReproducingKernel<D, 2>::template computeMany<K, 2>(s, weights, {&volume2_, &mass2_});
          }
          if (reading_.antisymmetricMomentum) mass2_.extendToGhosts(s);
          if (reading_.adjustWork == AdjustWork::Isentropic) volume2_.extendToGhosts(s);
          if (reading_.limitedViscosity) rkVelocityGradient<K>(s, volume2_, gradV_);
          sweep<K, 2>(s, volume2_, mass2_);
        }
      },
      s.kernel);
}

template <int D>
template <class K, int Order>
void PecmHydro<D>::sweep(StageContext<D>& s, const ReproducingKernel<D, Order>& volumeRk,
                         const ReproducingKernel<D, Order>& massRk) {
  using Basis = RkBasis<D, Order>;
  const double* b = s.ghosts->volumeAll();  // b_j = m_j / rho_j
  stableStep_ = hydroSweep(s, summation_, [&](std::size_t i) {
    // The readings as the owner's locals: kept in registers through the pair loop.
    const bool fullGradient = reading_.fullGradient, rkHeatGradient = reading_.rkHeatGradient,
               kernelViscousWork = reading_.kernelViscousWork, heat = heat_, adjust = adjust_,
               antisymmetric = reading_.antisymmetricMomentum,
               compatible = reading_.compatibleEnergy, fullWithinOnly = reading_.fullWithinOnly,
               energyWeightedSplit = reading_.energyWeightedSplit,
               limitedViscosity = reading_.limitedViscosity,
               adjustOnApproach = reading_.adjustOnApproach,
               heatOnApproach = reading_.heatOnApproach,
               adjustAcrossAlways = reading_.adjustAcrossAlways,
               adjustAcrossOnly = reading_.adjustAcrossOnly,
               splitOfSmaller = reading_.splitOfSmaller;
    const double splitWidth = reading_.splitWidth;
    const AdjustWork adjustWork = reading_.adjustWork;
    const PairState pairState = reading_.pairState;
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], hi = s.h[i], ei = s.e[i];
    const std::int32_t matterI = s.matter[i];
    const double shift = reading_.differencePressure ? pi : 0.0;  // k p_i
    const double mi = s.m[i];
    double drho = 0.0, de = 0.0, deWork = 0.0, muMax = 0.0;
    Vec<D> acc = Vec<D>::Zero();
    // The self term j = i of the momentum sum (v_ii = 0, x_ii = 0 elsewhere); the
    // antisymmetric form has none (its pair force with itself is zero).
    if (!reading_.differencePressure && !antisymmetric) {
      const double Wii = kernelValue<K, D>(0.0, hi);
      const Vec<D> g = fullGradient ? massRk.selfGradient(i, Wii)
                                    : massRk.kernelGradient(i, Vec<D>::Zero(), Wii, Vec<D>::Zero());
      acc -= b[i] * pi * g;
    }
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const std::size_t j = static_cast<std::size_t>(pair.j);
      const Vec<D>& xij = pair.xij;
      const double W = kernelValue<K, D>(pair.r, pair.hij);
      const Vec<D> gradW = kernelGradient<K>(pair);
      const typename Basis::Vector P = Basis::values(xij, hi);
      const typename Basis::Jacobian dP = Basis::gradients(xij, hi);
      const Vec<D> gradRk = volumeRk.gradient(i, P, dP, W, gradW);
      Vec<D> gradPecm = massRk.kernelGradient(i, P, dP, W, gradW);
      const std::int32_t matterJ = s.matter[j];
      // gradient = "full-within": the coefficients' share only between particles of a matter.
      const bool full = fullGradient && (!fullWithinOnly || matterI == matterJ);
      if (full) gradPecm += W * massRk.coefficientGradient(i, P);
      const ModularizingFactors& f = factors_.pair(matterI, matterJ);
      const double rhoij = 0.5 * (rhoi + s.density(pair.j));
      const Vec<D> vij = vi - s.velocity(pair.j);
      PecmPairState<D> q;
      if (usesRiemann(pairState, matterI, matterJ)) {
        const RiemannPairState<D> star = acousticPairState<D>(
            xij, pair.r, vi, s.velocity(pair.j), pi, s.p[j], rhoi * ci, s.density(pair.j) * s.c[j]);
        q = pecmRiemannPair<D>(vi, pi, star, shift);
      } else {
        const double approach =
            limitedViscosity ? crkReconstructedApproach<D>(vij, xij, gradV_[i], gradV_[j], pair.r,
                                                           hi, s.h[j], etaCrit_, etaFold_)
                             : vij.dot(xij);
        const bool across = matterI != matterJ;
        const bool adjustPair =
            adjust && (!adjustAcrossOnly || across) &&
            (!adjustOnApproach || vij.dot(xij) < 0.0 || (adjustAcrossAlways && across));
        q = pecmMeanPair<D>(vij, xij, pair.r2, pair.hij, pi, s.p[j], 0.5 * (ci + s.c[j]), rhoij, f,
                            shift, adjustPair, approach);
        muMax = std::max(muMax, std::abs(q.mu));
      }
      drho += b[j] * q.u.dot(gradRk);
      if (antisymmetric) {
        // a_ij = -[b_j q_ij grad_i W^PECM_ij - (m_j/m_i) b_i q_ji grad_j W^PECM_ji]: the
        // owner's printed term less the reaction of the reverse pair's, so that
        // m_i a_ij = -m_j a_ji (with q = p_j + Pi the reverse sum is p_i sum_j b_j grad W ~ 0:
        // the printed force is kept, as SPH's (p_i + p_j) / (rho_i rho_j) form keeps grad p).
        const Vec<D> xji = -xij;
        Vec<D> gradPecmJi = massRk.kernelGradient(j, xji, W, Vec<D>(-gradW));
        if (full) {
          gradPecmJi += W * massRk.coefficientGradient(j, Basis::values(xji, massRk[j].h));
        }
        const double qji = q.pressure + (pi - s.p[j]);  // q_ji = p_i + Pi_ij (literal pressure)
        const Vec<D> aij =
            -((b[j] * q.pressure) * gradPecm - (s.m[j] / mi * b[i] * qji) * gradPecmJi);
        acc += aij;
        // Compatible energy: the pair's work -m_i a_ij . v_ij split between the two (half
        // each, or CRKSPH's energy-weighted shares, which sum to 1 over the pair), and the
        // velocity adjustment's share -m_i a_ij . (u_ij - v_ij) / 2, which the reverse pair's
        // cancels (u_ij - v_ij is symmetric in the pair): an exchange, or none (adjust_work).
        if (compatible) {
          const double pairWork = -mi * aij.dot(vij);
          const double share = energyWeightedSplit
                                   ? crkWorkShare(mi, s.m[j], ei, s.energy(pair.j), pairWork,
                                                  splitWidth, splitOfSmaller)
                                   : 0.5;
          const Vec<D> phi = q.u - vij;  // Phi_ij (zero where the switch keeps it off)
          double phiCooling = 0.0;       // minus Phi's share of de_i/dt
          if (adjustWork == AdjustWork::Exchange) {
            phiCooling = 0.5 * aij.dot(phi);
          } else if (adjustWork == AdjustWork::Isentropic) {
            // Each side's own p dV of Phi's expansion, (p/rho) b Phi . grad W^RKPM, and the
            // pair's remainder (what makes the two sum to zero) shared by mass.
            const double ownI = pi / rhoi * b[j] * phi.dot(gradRk);
            const Vec<D> gradRkJi = volumeRk.gradient(j, Vec<D>(-xij), W, Vec<D>(-gradW));
            const double ownJ = s.p[j] / s.density(pair.j) * b[i] * phi.dot(gradRkJi);
            const double remainder = -(mi * ownI + s.m[j] * ownJ);
            phiCooling = -(ownI + remainder / (mi + s.m[j]));
          }
          deWork += share * pairWork / mi - phiCooling;
        }
      } else {
        acc -= (b[j] * q.pressure) * gradPecm;
      }
      // The viscous work's and the heat flux's gradients (viscous_work, heat_gradient).
      const Vec<D>& viscousGradient = kernelViscousWork ? gradW : gradRk;
      const Vec<D>& heatGradient = rkHeatGradient ? gradRk : gradW;
      double work =
          compatible ? 0.0 : pi * q.u.dot(gradRk) + q.viscousWork * q.u.dot(viscousGradient);
      if (heat && (!heatOnApproach || vij.dot(xij) < 0.0)) {
        work += pecmHeatFlux(0.5 * (zeta_[i] + zeta_[j]), rhoij, pair.r2, pair.hij, f.eta,
                             xij.dot(heatGradient), ei, s.energy(pair.j));
      }
      de += b[j] * work;
    });
    OwnerRates<D> r;
    r.drho = rhoi * drho;
    r.dv = acc;
    r.de = de / rhoi + deWork;
    const ModularizingFactors& own = factors_.own(matterI);
    r.signal = monaghanSignalSpeed(ci, own.alpha, own.beta, muMax);
    return r;
  });
}

template class PecmHydro<1>;
template class PecmHydro<2>;
template class PecmHydro<3>;

}  // namespace pecm
