#pragma once
// The kernel gradient of the SPH family of methods. A *correction* is a policy class that
// prepares per-particle data once per stage and hands the pair loop a gradient object:
//   template <class K, class Sweep> void apply(const StageContext<D>&, Sweep&& sweep);
//   long fallbacks() const;             // particles that fell back to a lower order
//   kModuleName, kOptionsTable, kDefaultForms (SphFormNames)
// and the gradient object provides
//   template <class K> Vec<D> pair(i, x_ij, r, h_ij, grad W_ij) const;   // grad_i W^C_ij
//   template <class K> Vec<D> self(i, h_i) const;                        // grad_i W^C_ii
//   static constexpr bool kSelfTerm;                                     // self() non-zero
// so the sweep is instantiated once per kernel and correction, with no call per pair that the
// compiler cannot inline. StandardGradient is plain SPH: grad_i W(r_ij, h_ij).
#include "framework/module/RunSetup.hpp"
#include "framework/module/StageContext.hpp"

namespace pecm {

// The defaults of a method's discrete forms ([METHOD] continuity, momentum_form, energy_form).
struct SphFormNames {
  const char* continuity;
  const char* momentum;
  const char* energy;
};

template <int D>
struct StandardGradient {
  static constexpr bool kSelfTerm = false;
  template <class K>
  Vec<D> pair(std::size_t, const Vec<D>&, double, double, const Vec<D>& gradW) const {
    return gradW;
  }
  template <class K>
  Vec<D> self(std::size_t, double) const {
    return Vec<D>::Zero();
  }
};

template <int D>
struct NoCorrection {
  static constexpr const char* kModuleName = "sph-hydro";
  static constexpr const char* kOptionsTable = "sph";
  static constexpr SphFormNames kDefaultForms{"mass", "symmetric", "symmetric"};
  explicit NoCorrection(const RunSetup<D>&) {}
  template <class K, class Sweep>
  void apply(const StageContext<D>&, Sweep&& sweep) {
    sweep(StandardGradient<D>{});
  }
  long fallbacks() const { return 0; }
};

}  // namespace pecm
