// Implementation of SphHydro (included by the files that instantiate a method).
#include "framework/run/PairLoop.hpp"
#include "physics/sph/SphHydro.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/SubstantialMatter.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"
#include "physics/common/ArtificialViscosity.hpp"
#include "physics/common/TimeStepLimits.hpp"

namespace pecm {

template <int D, class Correction>
SphHydro<D, Correction>::SphHydro(const RunSetup<D>& setup)
    : correction_(setup), matterCount_(setup.matters.size()) {
  const SphForms defaults = Correction::kDefaultForms;
  std::string energy = defaults.energy, continuity = defaults.continuity,
              momentum = defaults.momentum, pairState = "mean";
  if (auto options = setup.scene.root.optionalTable(Correction::kOptionsTable)) {
    energy = options->choice("energy_form", energy, {"symmetric", "own-pressure", "difference"});
    continuity = options->choice("continuity", continuity, {"mass", "volume"});
    momentum = options->choice("momentum_form", momentum, {"symmetric", "difference"});
    pairState = options->choice("pair_state", pairState, {"mean", "riemann", "riemann-interface"});
  }
  riemann_ = pairState == "riemann";
  riemannInterface_ = pairState == "riemann-interface";
  ownPressure_ = energy == "own-pressure";
  differenceEnergy_ = energy == "difference";
  volumeContinuity_ = continuity == "volume";
  differenceMomentum_ = momentum == "difference";
  summation_ = setup.requirements.densitySummation;
  for (const auto* m : setup.matters) {
    own_.push_back(m->factors());
    viscosity_ |= m->factors().viscosityOn() && !riemann_;
    heat_ |= m->factors().heatFluxOn();
  }
  for (const auto& a : own_) {
    for (const auto& b : own_) pair_.push_back(ModularizingFactors::pair(a, b));
  }
}

template <int D, class Correction>
FieldSet SphHydro<D, Correction>::reads() const {
  FieldSet s{Field::Position, Field::Velocity, Field::Density,
             Field::Energy,   Field::Pressure, Field::SoundSpeed};
  if (heat_) s.add(Field::VelocityDivergence);
  return s;
}

template <int D, class Correction>
void SphHydro<D, Correction>::evaluate(StageContext<D>& s) {
  if (heat_) {
    const double* divv = s.field(Field::VelocityDivergence);
    zeta_.resize(s.nAll);
    for (std::size_t j = 0; j < s.nAll; ++j) {
      const ModularizingFactors& f = own_[s.matter[j]];
      zeta_[j] = heatDiffusivity(s.h[j], s.c[j], divv[j], f.g1, f.g2);
    }
  }
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        if (viscosity_ && heat_)
          run<K, true, true>(s);
        else if (viscosity_)
          run<K, true, false>(s);
        else if (heat_)
          run<K, false, true>(s);
        else
          run<K, false, false>(s);
      },
      s.kernel);
}

template <int D, class Correction>
template <class K, bool Viscosity, bool Heat>
void SphHydro<D, Correction>::run(StageContext<D>& s) {
  correction_.template apply<K>(
      s, [&](const auto& gradient) { sweep<K, Viscosity, Heat>(s, gradient); });
}

template <int D, class Correction>
template <class K, bool Viscosity, bool Heat, class Gradient>
void SphHydro<D, Correction>::sweep(StageContext<D>& s, const Gradient& gradient) {
  StepLimit limit;
  for (std::size_t i = 0; i < s.n; ++i) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i];
    const double ci = s.c[i];
    const double hi = s.h[i];
    const double ei = s.e[i];
    const double Ai = s.p[i] / (rhoi * rhoi);
    const std::size_t mi = static_cast<std::size_t>(s.matter[i]);
    double drho = 0.0;
    double de = 0.0;
    Vec<D> acc = Vec<D>::Zero();
    double muMax = 0.0;
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const Index j = pair.j;
      const Vec<D>& xij = pair.xij;
      const double r2 = pair.r2, hij = pair.hij;
      const Vec<D> gradW = gradient.template pair<K>(i, xij, pair.r, hij, kernelGradient<K>(pair));
      const Vec<D> vij = vi - s.velocity(j);
      const double rhoj = s.density(j);
      const double mj = s.m[j];
      const double vdotgradW = vij.dot(gradW);
      double pij = 0.0;  // Pi_ij
      double rhoij = 0.0;
      const ModularizingFactors* f = nullptr;
      if constexpr (Viscosity || Heat) {
        rhoij = 0.5 * (rhoi + rhoj);
        f = &pair_[mi * matterCount_ + static_cast<std::size_t>(s.matter[j])];
      }
      if constexpr (Viscosity) {
        const ViscosityTerm q = monaghanViscosity(vij.dot(xij), r2, hij, 0.5 * (ci + s.c[j]), rhoij,
                                                  f->alpha, f->beta, f->eps);
        pij = q.pi;
        muMax = std::max(muMax, std::abs(q.mu));
      }
      const double Vj = mj / rhoj;
      if (riemann_ || (riemannInterface_ && s.matter[j] != s.matter[i])) {
        // Parshikov & Medin (2002): v_j -> 2 v*_ij - v_i and p_i + p_j -> 2 P*_ij in every form.
        const double Zi = rhoi * ci, Zj = rhoj * s.c[j];
        const RiemannPairState<D> star =
            acousticPairState<D>(xij, pair.r, vi, s.velocity(j), s.p[i], s.p[j], Zi, Zj);
        const double rate = 2.0 * (vi - star.v).dot(gradW);
        drho += (volumeContinuity_ ? rhoi * Vj : mj) * rate;
        const double pressure = differenceMomentum_ ? star.p - s.p[i] : star.p;
        acc -= (2.0 * Vj * pressure / rhoi) * gradW;
        de += (differenceEnergy_ ? s.p[i] : star.p) * Vj / rhoi * rate;
      } else {
        const double F = Ai + s.p[j] / (rhoj * rhoj) + pij;
        drho += (volumeContinuity_ ? rhoi * Vj : mj) * vdotgradW;
        if (differenceMomentum_) {
          acc -= (Vj * (s.p[j] - s.p[i]) / rhoi + mj * pij) * gradW;
        } else {
          acc -= (mj * F) * gradW;
        }
        if (differenceEnergy_) {
          de += (s.p[i] / rhoi * Vj + 0.5 * mj * pij) * vdotgradW;
        } else {
          de += ownPressure_ ? mj * (Ai + 0.5 * pij) * vdotgradW : 0.5 * mj * F * vdotgradW;
        }
      }
      if constexpr (Heat) {
        de += mj * heatFluxTerm(0.5 * (zeta_[i] + zeta_[j]), rhoij, r2, hij, f->eta, xij.dot(gradW),
                                ei, s.energy(j));
      }
    });
    if constexpr (Gradient::kSelfTerm) {
      // The corrected gradient's self term: only the symmetric momentum form sees it
      // (v_ii = 0, x_ii = 0, p_i - p_i = 0 elsewhere).
      if (!differenceMomentum_) acc -= (s.m[i] * 2.0 * Ai) * gradient.template self<K>(i, hi);
    }
    if (!summation_) s.drho[i] += drho;
    limit.offer(changeLimitedStep(rhoi, summation_ ? 0.0 : drho), ii, "density change");
    s.de[i] += de;
    for (int d = 0; d < D; ++d) s.dv[D * i + d] += acc[d];
    const ModularizingFactors& own = own_[mi];
    const double signal = ci + 1.2 * (own.alpha * ci + own.beta * muMax);
    if (signal > 0.0) limit.offer(hi / signal, ii, "signal speed");
    const double a = acc.norm();
    if (a > 0.0) limit.offer(std::sqrt(hi / a), ii, "acceleration");
  }
  stableStep_ = limit;
}

}  // namespace pecm
