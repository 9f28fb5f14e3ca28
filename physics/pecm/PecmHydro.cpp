#include "physics/pecm/PecmHydro.hpp"
#include "framework/run/PairLoop.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/SubstantialMatter.hpp"
#include "framework/run/Parallel.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"
#include "physics/common/TimeStepLimits.hpp"

namespace pecm {

template <int D>
PecmHydro<D>::PecmHydro(const RunSetup<D>& setup) : matterCount_(setup.matters.size()) {
  const std::string& method = setup.scene.method;
  std::string pressure = method == "pecm-consistent" ? "difference" : "literal";
  std::string gradient = "kernel";
  std::string pairState = "mean";
  std::string heatGradient = "kernel";
  std::string viscousWork = "rkpm";
  if (auto options = setup.scene.root.optionalTable(method)) {
    const long order = options->integer("order", 2);
    if (order < 1 || order > 2) {
      options->fail("order", "must be 1 or 2 (got " + std::to_string(order) + ")");
    }
    order_ = static_cast<int>(order);
    pressure = options->choice("pressure", pressure, {"literal", "difference"});
    gradient = options->choice("gradient", gradient, {"full", "kernel"});
    pairState = options->choice("pair_state", pairState, {"mean", "riemann", "riemann-interface"});
    heatGradient = options->choice("heat_gradient", heatGradient, {"kernel", "rkpm"});
    viscousWork = options->choice("viscous_work", viscousWork, {"rkpm", "kernel"});
  }
  rkHeatGradient_ = heatGradient == "rkpm";
  kernelViscousWork_ = viscousWork == "kernel";
  pairState_ = pairState == "riemann"             ? PairState::Riemann
               : pairState == "riemann-interface" ? PairState::RiemannInterface
                                                  : PairState::Mean;
  differencePressure_ = pressure == "difference";
  summation_ = setup.requirements.densitySummation;
  fullGradient_ = gradient == "full";
  for (const auto* m : setup.matters) {
    own_.push_back(m->factors());
    heat_ |= m->factors().heatFluxOn();
    adjust_ |= m->factors().velocityAdjustmentOn();
  }
  for (const auto& a : own_) {
    for (const auto& b : own_) pair_.push_back(ModularizingFactors::pair(a, b));
  }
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
  zeta_.assign(s.nAll, 0.0);
  if (heat_) {
    const double* divv = s.field(Field::VelocityDivergence);
    for (std::size_t j = 0; j < s.nAll; ++j) {
      const ModularizingFactors& f = own_[s.matter[j]];
      zeta_[j] = heatDiffusivity(s.h[j], s.c[j], divv[j], f.g1, f.g2);
    }
  }
  s.volumes(volumes_);
  const std::span<const double> masses(s.m, s.nAll);
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        const std::array<std::span<const double>, 2> weights{std::span<const double>(volumes_),
                                                             masses};
        if (order_ == 1) {
          ReproducingKernel<D, 1>::template computeMany<K, 2>(s, weights, {&volume1_, &mass1_});
          dispatch<K, 1>(s, volume1_, mass1_);
        } else {
          ReproducingKernel<D, 2>::template computeMany<K, 2>(s, weights, {&volume2_, &mass2_});
          dispatch<K, 2>(s, volume2_, mass2_);
        }
      },
      s.kernel);
}

template <int D>
template <class K, int Order>
void PecmHydro<D>::dispatch(StageContext<D>& s, const ReproducingKernel<D, Order>& volumeRk,
                            const ReproducingKernel<D, Order>& massRk) {
  auto withState = [&]<bool Heat, bool Adjust, bool Full>() {
    switch (pairState_) {
      case PairState::Mean:
        return sweep<K, Order, Heat, Adjust, Full, PairState::Mean>(s, volumeRk, massRk);
      case PairState::Riemann:
        return sweep<K, Order, Heat, Adjust, Full, PairState::Riemann>(s, volumeRk, massRk);
      case PairState::RiemannInterface:
        return sweep<K, Order, Heat, Adjust, Full, PairState::RiemannInterface>(s, volumeRk,
                                                                                massRk);
    }
  };
  withFlags(withState, heat_, adjust_, fullGradient_);
}

template <int D>
template <class K, int Order, bool Heat, bool Adjust, bool FullGradient,
          typename PecmHydro<D>::PairState State>
void PecmHydro<D>::sweep(StageContext<D>& s, const ReproducingKernel<D, Order>& volumeRk,
                         const ReproducingKernel<D, Order>& massRk) {
  // Readings as coefficients: p_j - kPressure p_i; the heat flux's gradient
  // grad W + kHeatRk (grad W^RKPM - grad W).
  const double kPressure = differencePressure_ ? 1.0 : 0.0;
  const double kHeatRk = rkHeatGradient_ ? 1.0 : 0.0;
  // The viscous pressure's work Pi/2 on u . grad W^RKPM (literal) or u . grad W (kernel).
  const double kViscousRk = kernelViscousWork_ ? 0.0 : 1.0;
  stableStep_ = parallelForLimit(s.n, [&](std::size_t i, StepLimit& limit) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], hi = s.h[i], ei = s.e[i];
    const std::size_t mi = static_cast<std::size_t>(s.matter[i]);
    double drho = 0.0, de = 0.0, muMax = 0.0;
    Vec<D> acc = Vec<D>::Zero();
    // The self term j = i of the momentum sum (v_ii = 0, x_ii = 0 elsewhere).
    if (!differencePressure_) {
      const double Wii = kernelValue<K, D>(0.0, hi);
      const Vec<D> g = fullGradient_
                           ? massRk.selfGradient(i, Wii)
                           : massRk.kernelGradient(i, Vec<D>::Zero(), Wii, Vec<D>::Zero());
      acc -= volumes_[i] * pi * g;
    }
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const Index j = pair.j;
      const Vec<D>& xij = pair.xij;
      const double r2 = pair.r2, hij = pair.hij;
      const double W = kernelValue<K, D>(pair.r, hij);
      const Vec<D> gradW = kernelGradient<K>(pair);
      using Basis = RkBasis<D, Order>;
      const typename Basis::Vector P = Basis::values(xij, hi);
      const typename Basis::Jacobian dP = Basis::gradients(xij, hi);
      const Vec<D> gradRk = volumeRk.gradient(i, P, dP, W, gradW);
      Vec<D> gradPecm = massRk.kernelGradient(i, P, dP, W, gradW);
      if constexpr (FullGradient) gradPecm += W * massRk.coefficientGradient(i, P);
      const std::size_t jj = static_cast<std::size_t>(j);
      const ModularizingFactors& f =
          pair_[mi * matterCount_ + static_cast<std::size_t>(s.matter[j])];
      const Vec<D> vij = vi - s.velocity(j);
      const double rhoij = 0.5 * (rhoi + s.density(j));
      const double cij = 0.5 * (ci + s.c[j]);
      const double pj = s.p[j];
      const double bj = volumes_[jj];
      Vec<D> u = vij;                         // v_ij + Phi_ij
      double pressure = pj - kPressure * pi;  // p_j (- p_i) + Pi_ij
      double viscousWork = 0.0;               // Pi_ij / 2
      auto riemannPair = [&] {
        // The pair's acoustic Riemann state replaces Pi and Phi: v_j -> 2 v* - v_i and
        // p_j -> 2 P* - p_i (physics/common/AcousticRiemann.hpp).
        const RiemannPairState<D> star = acousticPairState<D>(xij, pair.r, vi, s.velocity(j), pi,
                                                              pj, rhoi * ci, s.density(j) * s.c[j]);
        u = 2.0 * (vi - star.v);
        pressure = 2.0 * star.p - pi - kPressure * pi;
      };
      auto meanPair = [&] {
        const double vdotx = vij.dot(xij);
        if (vdotx < 0.0) {  // viscous pressure (a pressure, not divided by rho)
          const double mu = hij * vdotx / (r2 + f.eps * hij * hij);
          const double Pi = (-f.alpha * cij * mu + f.beta * mu * mu) * rhoij;
          muMax = std::max(muMax, std::abs(mu));
          pressure += Pi;
          viscousWork = 0.5 * Pi;
        }
        // Phi_ij vanishes with the sound speed: p_i - p_j = O(c^2) as c -> 0 (a gamma-law gas
        // has p = rho c^2 / gamma), so Phi = O(c); a cold gas (Noh's, c = 0) takes Phi = 0
        // rather than 0/0.
        if constexpr (Adjust) {
          if (cij > 0.0) {
            u += (f.delta * hij * (pi - pj) / ((r2 + f.theta * hij * hij) * cij * rhoij)) * xij;
          }
        }
      };
      if constexpr (State == PairState::Mean) {
        meanPair();
      } else if constexpr (State == PairState::Riemann) {
        riemannPair();
      } else {
        if (s.matter[j] != s.matter[i])
          riemannPair();
        else
          meanPair();
      }
      drho += bj * u.dot(gradRk);
      acc -= (bj * pressure) * gradPecm;
      double work = pi * u.dot(gradRk) + viscousWork * u.dot(gradW + kViscousRk * (gradRk - gradW));
      if constexpr (Heat) {
        const double zij = 0.5 * (zeta_[i] + zeta_[jj]);
        work += 2.0 * zij * rhoij * (ei - s.energy(j)) / (r2 + f.eta * hij * hij) *
                xij.dot(gradW + kHeatRk * (gradRk - gradW));
      }
      de += bj * work;
    });
    if (!summation_) s.drho[i] += rhoi * drho;
    s.de[i] += de / rhoi;
    limit.offer(changeLimitedStep(rhoi, summation_ ? 0.0 : rhoi * drho), ii, "density change");
    for (int d = 0; d < D; ++d) s.dv[D * i + d] += acc[d];
    const ModularizingFactors& own = own_[mi];
    const double signal = ci + 1.2 * (own.alpha * ci + own.beta * muMax);
    if (signal > 0.0) limit.offer(hi / signal, ii, "signal speed");
    const double a = acc.norm();
    if (a > 0.0) limit.offer(std::sqrt(hi / a), ii, "acceleration");
  });
}

template class PecmHydro<1>;
template class PecmHydro<2>;
template class PecmHydro<3>;

}  // namespace pecm
