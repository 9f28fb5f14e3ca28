#pragma once
// Module "sph-hydro": standard SPH, the paper's eqs. (1)-(3) (Ma & Zhao 2017, section 1):
//   drho_i/dt = sum_j m_j v_ij . grad_i W_ij
//   dv_i/dt   = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij
//   de_i/dt   = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij + heat flux
// with W_ij = W(r_ij, h_ij), h_ij = (h_i + h_j)/2, Monaghan's viscosity Pi_ij and the artificial
// heat flux (physics/common). The pair force is antisymmetric: momentum and total energy are
// conserved by the semi-discrete equations. A viscosity or heat flux whose coefficients are
// zero in every matter is not evaluated (a branch on a member that the sweep does not change).
// Option [sph] energy_form: "symmetric" (default, eq. 3 as printed) or "own-pressure":
//   de_i/dt = sum_j m_j (p_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij + heat flux (Monaghan 1992),
// which conserves total energy as well, and where a particle's energy changes by its own
// pressure only (with eq. 3 a cold particle next to a hot high-pressure one is driven to
// negative energy as soon as the pair separates: the paper's example 4 at its interface).
// Option [sph] continuity: "mass" (default, eq. 1 as printed: sum_j m_j v_ij . grad W) or
// "volume": drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij (the form of the paper's PECM mass
// equation), in which a light particle next to heavy ones does not get their masses' weight.
// With discretization.density = "summation" the density comes from the density-summation
// module and no continuity rate is added.
// Option [METHOD] momentum_form: "symmetric" (eq. 2 as printed) or "difference":
//   dv_i/dt = -(1/rho_i) sum_j V_j (p_j - p_i) grad_i W_ij - sum_j m_j Pi_ij grad_i W_ij,
// exact for linear pressure fields with a corrected gradient, not momentum-conserving; and
// energy_form "difference": de_i/dt = (p_i/rho_i) sum_j V_j v_ij . grad W + the viscous half.
// Option [METHOD] pair_state: "mean" (default: the forms above), "riemann" (every pair) or
// "riemann-interface" (pairs of two different matters only): the contact SPH of Parshikov &
// Medin (2002), with the pair's acoustic Riemann state (physics/common/AcousticRiemann.hpp) in
// place of the pair means, v_j -> 2 v*_ij - v_i and p_i + p_j -> 2 P*_ij:
//   drho_i/dt: v_ij -> 2 (v_i - v*_ij);  dv_i/dt = -(2/rho_i) sum_j V_j P*_ij grad W (symmetric)
//   or -(2/rho_i) sum_j V_j (P*_ij - p_i) grad W (difference);
//   de_i/dt = (2/rho_i) sum_j V_j P*_ij (v_i - v*_ij) . grad W (symmetric, own-pressure) or
//   p_i in place of P*_ij (difference).
// P*'s compression term replaces the artificial viscosity on those pairs (Pi_ij is not added).
// With the plain kernel gradient and the symmetric forms momentum and total energy stay exact.
// Time step (Monaghan 1989): dt_i = h_i / (c_i + 1.2 (alpha c_i + beta max_j |mu_ij|)), and
// sqrt(h_i / |a_i|).
//
// The pair interactions are physics/sph/SphPairPhysics.hpp's named functions.
// The class is the SPH family: the Correction policy (physics/sph/KernelGradient.hpp) replaces
// grad_i W_ij by a corrected gradient: none for sph, the reproducing kernel for rkpm
// (physics/rkpm), CSPM's normalised gradient for cspm (physics/cspm). The options are read from
// the method's table ([sph], [rkpm], [cspm]).
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "physics/common/MatterPairFactors.hpp"
#include "physics/common/PairState.hpp"
#include "physics/sph/KernelGradient.hpp"
#include "physics/sph/SphPairPhysics.hpp"

namespace pecm {

template <int D, class Correction = NoCorrection<D>>
class SphHydro final : public PhysicsModule<D> {
 public:
  explicit SphHydro(const RunSetup<D>& setup);
  static constexpr const char* kName = Correction::kModuleName;
  std::string name() const override { return kName; }
  FieldSet reads() const override;
  FieldSet writes() const override {
    return {Field::Acceleration, Field::DensityRate, Field::EnergyRate};
  }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return stableStep_; }
  long fallbacks() const { return correction_.fallbacks(); }

 private:
  // One sweep per kernel and gradient; the options are run-time branches on members that do
  // not change during the sweep.
  template <class K, class Gradient>
  void sweep(StageContext<D>& s, const Gradient& gradient);
  // The neighbours' weights (SphNeighbour: m p / rho^2, V p) and the heat diffusivity, real
  // then ghost, refreshed every stage.
  void prepareWeights(const StageContext<D>& s);

  Correction correction_;
  MatterPairFactors factors_;
  SphPairForms forms_;
  PairState pairState_ = PairState::Mean;
  bool viscosity_ = false;
  bool heat_ = false;
  bool summation_ = false;       // density by summation: no continuity rate
  std::vector<double> mA_, Vp_;  // m_j p_j / rho_j^2, V_j p_j
  std::vector<double> zeta_;     // heat diffusivity per particle, real then ghost
  StepLimit stableStep_;
};

// Standard SPH, the module without a gradient correction (as a one-parameter template for the
// module factories).
template <int D>
using PlainSphHydro = SphHydro<D>;

extern template class SphHydro<1>;
extern template class SphHydro<2>;
extern template class SphHydro<3>;

}  // namespace pecm
