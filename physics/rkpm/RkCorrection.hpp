#pragma once
// RKPM's kernel gradient (Liu, Jun & Zhang 1995): grad_i W^R_ij of the volume-weighted
// reproducing kernel of order n_c (physics/common/ReproducingKernel.hpp), the full derivative
// (correction coefficients differentiated too), self term included. Option:
//   [rkpm] order = 1      # n_c: 0 (Shepard), 1 (linear, default) or 2 (quadratic)
#include <variant>
#include <vector>

#include "physics/common/ReproducingKernel.hpp"
#include "physics/sph/KernelGradient.hpp"

namespace pecm {

template <int D, int Order>
struct RkGradient {
  static constexpr bool kSelfTerm = true;
  const ReproducingKernel<D, Order>* rk;
  template <class K>
  Vec<D> pair(std::size_t i, const Vec<D>& xij, double r, double hij, const Vec<D>& gradW) const {
    return rk->gradient(i, xij, kernelValue<K, D>(r, hij), gradW);
  }
  template <class K>
  Vec<D> self(std::size_t i, double hi) const {
    return rk->selfGradient(i, kernelValue<K, D>(0.0, hi));
  }
};

template <int D>
class RkCorrection {
 public:
  static constexpr const char* kModuleName = "rkpm-hydro";
  static constexpr const char* kOptionsTable = "rkpm";
  static constexpr SphFormNames kDefaultForms{"volume", "difference", "difference"};
  explicit RkCorrection(const RunSetup<D>& setup);
  int order() const { return order_; }

  template <class K, class Sweep>
  void apply(const StageContext<D>& s, Sweep&& sweep) {
    const std::span<const double> volumes = s.volumes();
    std::visit(
        [&](auto& rk) {
          rk.template compute<K>(s, volumes);
          using RK = std::decay_t<decltype(rk)>;
          sweep(RkGradient<D, RK::kOrder>{&rk});
        },
        kernels_);
  }
  long fallbacks() const {
    return std::visit([](const auto& rk) { return rk.fallbacks(); }, kernels_);
  }

 private:
  int order_ = 1;
  std::variant<ReproducingKernel<D, 0>, ReproducingKernel<D, 1>, ReproducingKernel<D, 2>> kernels_;
};

}  // namespace pecm
