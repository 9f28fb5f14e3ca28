#include "physics/conduction/HeatConduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/module/PairLoop.hpp"
#include "framework/scene/SceneNode.hpp"
#include "physics/common/MatterTable.hpp"

namespace pecm {

template <int D>
HeatConduction<D>::HeatConduction(const RunSetup<D>& setup) {
  if (!setup.options) {
    throw InputError(
        "module 'heat-conduction' is configured by a [[module]] table (type = "
        "\"heat-conduction\", conductivity, heat_capacity); name it there");
  }
  const SceneNode& node = *setup.options;
  implicit_ = node.choice("integration", "implicit", {"implicit", "explicit"}) == "implicit";
  const double eta = node.positive("eta", 0.01);
  eta2_ = eta * eta;
  normalized_ = node.choice("correction", "normalized", {"normalized", "none"}) == "normalized";
  conductivity_ = perMatter(node, "conductivity", setup.matters);
  heatCapacity_ = perMatter(node, "heat_capacity", setup.matters);
  for (const SubstantialMatter* m : setup.matters) {
    const auto id = static_cast<std::size_t>(m->id());
    if (conductivity_[id] > 0.0 && !(heatCapacity_[id] > 0.0)) {
      node.fail("heat_capacity",
                "needs c_v > 0 for matter '" + m->name() + "', which conducts (T = e / c_v)");
    }
  }
}

template <int D>
template <class K>
void HeatConduction<D>::sweep(StageContext<D>& s) {
  temperature_.resize(s.nAll);
  parallelFor(s.nAll, [&](std::size_t j) {
    const auto id = static_cast<std::size_t>(s.matter[j]);
    temperature_[j] =
        heatCapacity_[id] > 0.0 ? s.energy(static_cast<Index>(j)) / heatCapacity_[id] : 0.0;
  });
  // F_ij = (x_ij . grad_i W_ij) / (r_ij^2 + eta^2) = W'(r) r / (r^2 + eta^2).
  auto pairFactor = [&](const PairGeometry<D>& pair) {
    return kernelDerivative<K, D>(pair.r, pair.hij) * pair.r /
           (pair.r2 + eta2_ * pair.hij * pair.hij);
  };
  scale_.assign(s.nAll, 1.0);
  if (normalized_) {
    parallelFor(s.n, [&](std::size_t i) {
      double sum = 0.0;
      const Vec<D> xi = s.position(static_cast<Index>(i));
      forEachPair<K>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
        sum -= s.volume(pair.j) * pair.r2 * pairFactor(pair);
      });
      scale_[i] = sum / D;
    });
    s.ghosts->copyToGhosts(scale_.data(), s.n);
  }
  limit_ = parallelForLimit(s.n, [&](std::size_t i, StepLimit& local) {
    const double ki = conductivity_[static_cast<std::size_t>(s.matter[i])];
    if (!(ki > 0.0)) return;
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const double rhoi = s.density(static_cast<Index>(i));
    double rate = 0.0;
    forEachPair<K>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
      const std::size_t j = static_cast<std::size_t>(pair.j);
      const double kj = conductivity_[static_cast<std::size_t>(s.matter[j])];
      if (!(kj > 0.0)) return;
      const double correction = 2.0 / (scale_[i] + scale_[j]);
      rate += 4.0 * s.m[j] / (rhoi * s.density(pair.j)) * (ki * kj / (ki + kj)) *
              (temperature_[i] - temperature_[j]) * pairFactor(pair) * correction;
    });
    smallestExplicitStep_ = std::min(smallestExplicitStep_, limit_.dt);
    s.de[i] += rate;
    const double cv = heatCapacity_[static_cast<std::size_t>(s.matter[i])];
    local.offer(kStableFactor * rhoi * cv * s.h[i] * s.h[i] / ki, static_cast<Index>(i),
                "heat conduction");
  });
}

template <int D>
void HeatConduction<D>::evaluate(StageContext<D>& s) {
  std::visit([&](auto k) { sweep<decltype(k)>(s); }, s.kernel);
}

template <int D>
std::string HeatConduction<D>::report() const {
  if (!implicit_ || !std::isfinite(smallestExplicitStep_)) return {};
  char line[200];
  std::snprintf(line, sizeof line,
                "implicit; its explicit stable step would be %.3e s at Courant "
                "number 1 (the smallest met)",
                smallestExplicitStep_);
  return line;
}

template class HeatConduction<1>;
template class HeatConduction<2>;
template class HeatConduction<3>;

}  // namespace pecm
