// Implementation of SphHydro (included by the files that instantiate a method).
#include "framework/module/PairLoop.hpp"
#include "physics/sph/SphHydro.hpp"

#include <algorithm>
#include <cmath>

#include "framework/base/Parallel.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"
#include "physics/common/ArtificialViscosity.hpp"
#include "physics/common/HydroSweep.hpp"

namespace pecm {

template <int D, class Correction>
SphHydro<D, Correction>::SphHydro(const RunSetup<D>& setup)
    : correction_(setup), factors_(setup.matters) {
  const SphFormNames defaults = Correction::kDefaultForms;
  std::string energy = defaults.energy, continuity = defaults.continuity,
              momentum = defaults.momentum;
  const auto options = setup.scene.root.optionalTable(Correction::kOptionsTable);
  if (options) {
    energy = options->choice("energy_form", energy, {"symmetric", "own-pressure", "difference"});
    continuity = options->choice("continuity", continuity, {"mass", "volume"});
    momentum = options->choice("momentum_form", momentum, {"symmetric", "difference"});
  }
  pairState_ = readPairState(options);
  forms_.energy = energy == "own-pressure" ? SphEnergyForm::OwnPressure
                  : energy == "difference" ? SphEnergyForm::Difference
                                           : SphEnergyForm::Symmetric;
  forms_.volumeContinuity = continuity == "volume";
  forms_.differenceMomentum = momentum == "difference";
  summation_ = setup.requirements.densitySummation;
  // A Riemann state on every pair holds the dissipation itself (P*): no viscosity then.
  viscosity_ = factors_.anyViscosity() && pairState_ != PairState::Riemann;
  heat_ = factors_.anyHeatFlux();
}

template <int D, class Correction>
FieldSet SphHydro<D, Correction>::reads() const {
  FieldSet s{Field::Position, Field::Velocity, Field::Density,
             Field::Energy,   Field::Pressure, Field::SoundSpeed};
  if (heat_) s.add(Field::VelocityDivergence);
  return s;
}

template <int D, class Correction>
void SphHydro<D, Correction>::prepareWeights(const StageContext<D>& s) {
  mA_.resize(s.nAll);
  Vp_.resize(s.nAll);
  const double* V = s.ghosts->volumeAll();
  for (std::size_t j = 0; j < s.nAll; ++j) {
    const double rho = s.density(static_cast<Index>(j));
    mA_[j] = s.m[j] * s.p[j] / (rho * rho);
    Vp_[j] = V[j] * s.p[j];
  }
  if (heat_) factors_.fillHeatDiffusivity(s, zeta_);
}

template <int D, class Correction>
void SphHydro<D, Correction>::evaluate(StageContext<D>& s) {
  prepareWeights(s);
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        correction_.template apply<K>(s, [&](const auto& gradient) { sweep<K>(s, gradient); });
      },
      s.kernel);
}

template <int D, class Correction>
template <class K, class Gradient>
void SphHydro<D, Correction>::sweep(StageContext<D>& s, const Gradient& gradient) {
  const double* V = s.ghosts->volumeAll();
  const double* mA = mA_.data();
  const double* Vp = Vp_.data();
  const double* zeta = zeta_.data();
  stableStep_ = hydroSweep(s, summation_, [&](std::size_t i) {
    // The options as the owner's locals: the compiler keeps them in registers through the pair
    // loop (read through the closure, they are loaded again at every pair: +10 % in 1D).
    const SphPairForms forms = forms_;
    const PairState pairState = pairState_;
    const bool viscosity = viscosity_, heat = heat_, factors = viscosity_ || heat_;
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i], ci = s.c[i], hi = s.h[i], ei = s.e[i];
    const SphOwner owner = SphOwner::of(s.p[i], rhoi);
    const std::int32_t matterI = s.matter[i];
    OwnerRates<D> r;
    double muMax = 0.0;
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const std::size_t j = static_cast<std::size_t>(pair.j);
      const Vec<D> g =
          gradient.template pair<K>(i, pair.xij, pair.r, pair.hij, kernelGradient<K>(pair));
      const SphNeighbour nb{s.m[j], V[j], mA[j], Vp[j]};
      const std::int32_t matterJ = s.matter[j];
      // The pair's factors and mean density, once (the viscosity and the heat flux use them).
      const ModularizingFactors* f = factors ? &factors_.pair(matterI, matterJ) : nullptr;
      const double rhoij = factors ? 0.5 * (rhoi + s.density(pair.j)) : 0.0;
      SphPairRates<D> rates;
      if (usesRiemann(pairState, matterI, matterJ)) {
        const RiemannPairState<D> star =
            acousticPairState<D>(pair.xij, pair.r, vi, s.velocity(pair.j), owner.p, s.p[j],
                                 rhoi * ci, s.density(pair.j) * s.c[j]);
        rates = sphRiemannPair(forms, owner, nb, vi, star, g);
      } else {
        const Vec<D> vij = vi - s.velocity(pair.j);
        double Pi = 0.0;
        if (viscosity) {
          const ViscosityTerm q =
              monaghanViscosity(vij.dot(pair.xij), pair.r2, pair.hij, 0.5 * (ci + s.c[j]), rhoij,
                                f->alpha, f->beta, f->eps);
          Pi = q.pi;
          muMax = std::max(muMax, std::abs(q.mu));
        }
        rates = sphMeanPair(forms, owner, nb, vij, g, Pi);
      }
      r.drho += rates.drho;
      r.dv += rates.dv;
      r.de += rates.de;
      if (heat) {
        r.de += nb.m * heatFluxTerm(0.5 * (zeta[i] + zeta[j]), rhoij, pair.r2, pair.hij, f->eta,
                                    pair.xij.dot(g), ei, s.energy(pair.j));
      }
    });
    if constexpr (Gradient::kSelfTerm) {
      // The corrected gradient's self term: only the symmetric momentum form sees it
      // (v_ii = 0, x_ii = 0, p_i - p_i = 0 elsewhere).
      if (!forms.differenceMomentum) {
        r.dv -= (s.m[i] * 2.0 * owner.A) * gradient.template self<K>(i, hi);
      }
    }
    if (forms.volumeContinuity) r.drho *= rhoi;
    const ModularizingFactors& own = factors_.own(matterI);
    r.signal = monaghanSignalSpeed(ci, own.alpha, own.beta, muMax);
    return r;
  });
}

}  // namespace pecm
