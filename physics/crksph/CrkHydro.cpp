#include "physics/crksph/CrkHydro.hpp"
#include "framework/run/PairLoop.hpp"

#include <algorithm>
#include <cmath>

#include "framework/run/Parallel.hpp"
#include "framework/scene/Scene.hpp"
#include "physics/common/AcousticRiemann.hpp"
#include "physics/common/TimeStepLimits.hpp"

namespace pecm {

template <int D>
CrkHydro<D>::CrkHydro(const RunSetup<D>& setup) {
  if (auto options = setup.scene.root.optionalTable("crksph")) {
    cl_ = options->positive("cl", 2.0, /*allowZero=*/true);
    cq_ = options->positive("cq", 1.0, /*allowZero=*/true);
    splitWidth_ = options->positive("split_width", splitWidth_, /*allowZero=*/true);
    splitOfSmaller_ = options->choice("split_scale", "sum", {"sum", "smaller"}) == "smaller";
    energyWeighted_ = options->choice("work_split", "energy-weighted",
                                      {"equal", "energy-weighted"}) == "energy-weighted";
    const std::string pairState =
        options->choice("pair_state", "mean", {"mean", "riemann", "riemann-interface"});
    pairState_ = pairState == "riemann"             ? PairState::Riemann
                 : pairState == "riemann-interface" ? PairState::RiemannInterface
                                                    : PairState::Mean;
    reconstruct_ = options->choice("reconstruction", "none", {"none", "limited"}) == "limited";
  }
  summation_ = setup.requirements.densitySummation;
  etaCrit_ = 1.0 / setup.scene.hOverDx;
  etaFold_ = 0.2 * etaCrit_;
}

template <int D>
template <class K>
void CrkHydro<D>::velocityGradient(const StageContext<D>& s) {
  using Tensor = Eigen::Matrix<double, D, D>;
  gradV_.resize(s.nAll);
  parallelFor(s.n, [&](std::size_t i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const Vec<D> vi = s.velocity(static_cast<Index>(i));
    Tensor g = Tensor::Zero();
    forEachPair<K>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
      const Vec<D> gi =
          rk_.gradient(i, pair.xij, kernelValue<K, D>(pair.r, pair.hij), kernelGradient<K>(pair));
      g += (s.volume(pair.j) * (s.velocity(pair.j) - vi)) * gi.transpose();
    });
    gradV_[i] = g;
  });
  // Ghosts: a periodic image copies its source; a mirror across axis a flips v_a and x_a, so
  // the entries with exactly one index a change sign.
  const auto& images = s.ghosts->images();
  for (std::size_t k = 0; k < images.size(); ++k) {
    Tensor g = gradV_[static_cast<std::size_t>(images[k].source)];
    if (images[k].scale < 0.0) {
      const int a = images[k].axis;
      g.row(a) *= -1.0;
      g.col(a) *= -1.0;
    }
    gradV_[s.n + k] = g;
  }
}

template <int D>
double CrkHydro<D>::workShare(double mi, double mj, double ei, double ej, double pairWork) const {
  const double bi = mi / (mi + mj);
  const double eji = ej - ei;
  // w (|e_i| + |e_j|), or w min(|e_i|, |e_j|): then the colder particle's share of a cooling
  // pair's work, b_i (1 + chi), falls with its own energy and cannot take it below zero.
  const double scale =
      splitOfSmaller_ ? std::min(std::abs(ei), std::abs(ej)) : std::abs(ei) + std::abs(ej);
  const double width = splitWidth_ * scale + 1e-300;
  const double sign = pairWork > 0.0 ? 1.0 : (pairWork < 0.0 ? -1.0 : 0.0);
  const double chi = sign * eji / (std::abs(eji) + width);
  return chi > 0.0 ? bi + chi * (1.0 - bi) : bi * (1.0 + chi);
}

template <int D>
void CrkHydro<D>::evaluate(StageContext<D>& s) {
  s.volumes(volumes_);
  std::visit(
      [&](auto k) {
        using K = decltype(k);
        rk_.template compute<K>(s, volumes_);
        rk_.extendToGhosts(s);
        if (reconstruct_) velocityGradient<K>(s);
        dispatch<K>(s);
      },
      s.kernel);
}

template <int D>
template <class K>
void CrkHydro<D>::dispatch(StageContext<D>& s) {
  auto withState = [&]<bool Reconstruct, bool EnergyWeighted>() {
    switch (pairState_) {
      case PairState::Mean:
        return sweep<K, Reconstruct, EnergyWeighted, PairState::Mean>(s);
      case PairState::Riemann:
        return sweep<K, Reconstruct, EnergyWeighted, PairState::Riemann>(s);
      case PairState::RiemannInterface:
        return sweep<K, Reconstruct, EnergyWeighted, PairState::RiemannInterface>(s);
    }
  };
  withFlags(withState, reconstruct_, energyWeighted_);
}

template <int D>
template <class K, bool Reconstruct, bool EnergyWeighted, typename CrkHydro<D>::PairState State>
void CrkHydro<D>::sweep(StageContext<D>& s) {
  constexpr double kEps2 = 0.01;
  stableStep_ = parallelForLimit(s.n, [&](std::size_t i, StepLimit& limit) {
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const Vec<D> vi = s.velocity(ii);
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], hi = s.h[i];
    const double Vi = volumes_[i];
    double drho = 0.0, work = 0.0, muMax = 0.0;
    Vec<D> force = Vec<D>::Zero();
    forEachPair<K>(s, i, xi, hi, [&](const PairGeometry<D>& pair) {
      const Index j = pair.j;
      const std::size_t jj = static_cast<std::size_t>(j);
      const Vec<D>& xij = pair.xij;
      const double r2 = pair.r2;
      const double W = kernelValue<K, D>(pair.r, pair.hij);
      const Vec<D> gradW = kernelGradient<K>(pair);
      // grad_i W^R_ij, and grad_j W^R_ji (x_ji = -x_ij, grad_j W_ji = -grad_i W_ij).
      const Vec<D> gi = rk_.gradient(i, xij, W, gradW);
      const Vec<D> gj = rk_.gradient(jj, Vec<D>(-xij), W, Vec<D>(-gradW));
      const Vec<D> vij = vi - s.velocity(j);
      if (State == PairState::Riemann ||
          (State == PairState::RiemannInterface && s.matter[j] != s.matter[i])) {
        // The pair's acoustic Riemann state: p_i + p_j + Q_i + Q_j -> 2 P*, each side receives
        // the work of the contact pressure on its own motion relative to v*, v_ij -> 2 (v_i - v*)
        // in the mass equation (physics/common/AcousticRiemann.hpp).
        const RiemannPairState<D> star = acousticPairState<D>(
            xij, pair.r, vi, s.velocity(j), pi, s.p[j], rhoi * ci, s.density(j) * s.c[j]);
        const Vec<D> Fij = (-Vi * volumes_[jj] * star.p) * (gi - gj);
        force += Fij;
        work -= Fij.dot(vi - star.v);
        drho += volumes_[jj] * 2.0 * (vi - star.v).dot(gi);
        return;
      }
      const double hj = s.h[j];
      double vx = vij.dot(xij);
      if constexpr (Reconstruct) {
        const Vec<D> half = 0.5 * xij;
        const Vec<D> di = gradV_[i] * half, dj = gradV_[jj] * half;
        const double gi2 = half.dot(di), gj2 = half.dot(dj);
        double phi = 0.0;
        if (gi2 * gj2 > 0.0) {
          const double ai = std::abs(gi2), aj = std::abs(gj2);
          const double r = std::min(ai, aj) / std::max(ai, aj);  // min(g_i / g_j, g_j / g_i)
          phi = 4.0 * r / ((1.0 + r) * (1.0 + r));
          const double eta = pair.r / std::max(hi, hj);
          if (eta < etaCrit_) {
            const double fold = (eta - etaCrit_) / etaFold_;
            phi *= std::exp(-fold * fold);
          }
        }
        vx = (vij - phi * (di + dj)).dot(xij);
      }
      const double mui = std::min(0.0, vx / hi / (r2 / (hi * hi) + kEps2));
      const double muj = std::min(0.0, vx / hj / (r2 / (hj * hj) + kEps2));
      const double Qi = rhoi * (-cl_ * ci * mui + cq_ * mui * mui);
      const double Qj = s.density(j) * (-cl_ * s.c[j] * muj + cq_ * muj * muj);
      muMax = std::max(muMax, std::abs(mui));
      const Vec<D> Fij = (-0.5 * Vi * volumes_[jj] * (pi + s.p[j] + Qi + Qj)) * (gi - gj);
      force += Fij;
      const double pairWork = -Fij.dot(vij);
      if constexpr (EnergyWeighted)
        work += workShare(s.m[i], s.m[j], s.e[i], s.energy(j), pairWork) * pairWork;
      else
        work += 0.5 * pairWork;
      drho += volumes_[jj] * vij.dot(gi);
    });
    const double mi = s.m[i];
    if (!summation_) s.drho[i] += rhoi * drho;
    s.de[i] += work / mi;
    for (int d = 0; d < D; ++d) s.dv[D * i + d] += force[d] / mi;
    const double signal = ci + 1.2 * (cl_ * ci + cq_ * muMax);
    if (signal > 0.0) limit.offer(hi / signal, ii, "signal speed");
    const double a = force.norm() / mi;
    if (a > 0.0) limit.offer(std::sqrt(hi / a), ii, "acceleration");
    limit.offer(changeLimitedStep(rhoi, summation_ ? 0.0 : rhoi * drho), ii, "density change");
  });
}

template class CrkHydro<1>;
template class CrkHydro<2>;
template class CrkHydro<3>;

}  // namespace pecm
