#pragma once
// The modularizing factors a hydro member uses (Ma & Zhao 2017, section 3): each matter's own
// (for its time-step limit) and, for every ordered pair of matters (a, b), the arithmetic mean
// of their coefficients (ModularizingFactors::pair), as one flat table indexed a * count + b.
// Also which terms any matter switches on, and the artificial heat flux's diffusivity
//   zeta_i = g1 h_i c_i + g2 h_i^2 (|div v_i| - div v_i)      (ArtificialHeatFlux.hpp)
// of every particle, real then ghost, with its own matter's g1 and g2.
#include <cstdint>
#include <vector>

#include "framework/core/ModularizingFactors.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/module/StageContext.hpp"
#include "physics/common/ArtificialHeatFlux.hpp"

namespace pecm {

class MatterPairFactors {
 public:
  explicit MatterPairFactors(const std::vector<const SubstantialMatter*>& matters)
      : count_(matters.size()) {
    for (const auto* m : matters) own_.push_back(m->factors());
    for (const auto& a : own_) {
      for (const auto& b : own_) pair_.push_back(ModularizingFactors::pair(a, b));
    }
  }

  const ModularizingFactors& own(std::int32_t matter) const {
    return own_[static_cast<std::size_t>(matter)];
  }
  const ModularizingFactors& pair(std::int32_t a, std::int32_t b) const {
    return pair_[static_cast<std::size_t>(a) * count_ + static_cast<std::size_t>(b)];
  }
  bool anyViscosity() const { return any(&ModularizingFactors::viscosityOn); }
  bool anyHeatFlux() const { return any(&ModularizingFactors::heatFluxOn); }
  bool anyVelocityAdjustment() const { return any(&ModularizingFactors::velocityAdjustmentOn); }

  // zeta of every particle of s (size nAll), from the stage's velocity divergence;
  // convergenceOnly drops the g1 h c part (only the converging flow's g2 part is kept).
  template <int D>
  void fillHeatDiffusivity(const StageContext<D>& s, std::vector<double>& zeta,
                           bool convergenceOnly = false) const {
    const double* divv = s.field(Field::VelocityDivergence);
    zeta.resize(s.nAll);
    for (std::size_t j = 0; j < s.nAll; ++j) {
      const ModularizingFactors& f = own(s.matter[j]);
      zeta[j] = heatDiffusivity(s.h[j], s.c[j], divv[j], convergenceOnly ? 0.0 : f.g1, f.g2);
    }
  }

 private:
  bool any(bool (ModularizingFactors::*on)() const) const {
    for (const auto& f : own_) {
      if ((f.*on)()) return true;
    }
    return false;
  }

  std::size_t count_ = 0;
  std::vector<ModularizingFactors> own_;
  std::vector<ModularizingFactors> pair_;
};

}  // namespace pecm
