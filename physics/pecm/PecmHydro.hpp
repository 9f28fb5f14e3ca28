#pragma once
// Module "pecm-hydro": the discrete equations of PECM (Ma & Zhao 2017, section 3):
//   drho_i/dt = rho_i sum_j b_j (v_ij + Phi_ij) . grad_i W^RKPM_ij
//   dv_i/dt   = - sum_j b_j (p_j + Pi_ij) grad_i W^PECM_ij
//   de_i/dt   = (1/rho_i) sum_j b_j [(p_i + Pi_ij / 2)(v_ij + Phi_ij) + H_ij] . grad_i W^RKPM_ij
// with b_j = m_j / rho_j, W^RKPM the volume-weighted and W^PECM the mass-weighted
// (sum_j b_j rho_j C_ij W_ij x_ij^m = delta_m0, m <= n_c) reproducing kernel of order n_c
// (physics/common/ReproducingKernel.hpp), and the modularizing factors of each matter pair:
//   Pi_ij  = (-alpha c_ij mu_ij + beta mu_ij^2) rho_ij   if v_ij . x_ij < 0 (a pressure)
//   H_ij   = 2 zeta_ij rho_ij (e_i - e_j) x_ij / (r_ij^2 + eta h_ij^2)
//   Phi_ij = delta h_ij x_ij (p_i - p_j) / ((r_ij^2 + theta h_ij^2) c_ij rho_ij)
// mu_ij and zeta_i as in SPH; the pair interaction is PecmPairPhysics.hpp's. Sums include
// j = i (the paper's sum_{j=1}^N).
// Readings (docs/methods.md), options of the method's table ([pecm] or [pecm-consistent]),
// read by PecmReading.hpp; "(default)" below marks the literal reading's form, and
// reading = "compatible" (pecm's default) takes momentum = "antisymmetric", energy =
// "compatible", work_split = "energy-weighted", gradient = "full-within", adjust_switch =
// "approach" and heat_switch = "convergence":
//   order    = 2                      n_c (Table 3)
//   pressure = "literal" (pecm: p_j) | "difference" (pecm-consistent: p_j - p_i)
//   gradient = "kernel" (C_i held fixed, default) | "full" (C_i differentiated too) for
//              grad W^PECM | "full-within" (full between particles of one matter, kernel
//              between two matters: the kernel-only gradient is what holds an interface closed)
//   heat_gradient = "kernel" (default: H_ij . grad W_ij, x . grad W <= 0, heat flows from hot
//              to cold only) | "rkpm" (H_ij . grad W^RKPM as printed; the order-2 corrected
//              gradient changes sign inside the support and is anti-diffusive for some pairs:
//              example 5 stops within nanoseconds)
//   viscous_work = "rkpm" (default, as printed: (Pi_ij / 2) u . grad W^RKPM) | "kernel"
//              ((Pi_ij / 2) u . grad W_ij >= 0: viscosity only heats; the corrected gradient
//              can point against x_ij and cool a cold particle next to a hot one: Sedov stops)
//   momentum = "printed" (default) | "antisymmetric" (with pressure = "literal"): the pair's
//              acceleration a_ij = -[b_j q_ij grad_i W^PECM_ij - (m_j/m_i) b_i q_ji
//              grad_j W^PECM_ji], the printed term less the reaction of the reverse pair's, so
//              that m_i a_ij = -m_j a_ji (momentum conserved to round-off)
//   energy   = "printed" (default) | "compatible" (with momentum = "antisymmetric"): each
//              pair's work split between its particles, de_i/dt = -(1/2) sum_j a_ij . u_ij
//              plus the heat flux (CRKSPH's compatible energy, Owen 2014): total energy
//              conserved to the integrator's error
//   work_split = "equal" (default) | "energy-weighted" (energy = "compatible"): the pair's
//              work -m_i a_ij . v_ij half to each, or CRKSPH's shares (crkWorkShare), which
//              heat the colder and cool the hotter and keep a cold particle's energy positive
//   corrections = "per-stage" (default) | "per-step": the two reproducing kernels' coefficients
//              computed at each stage, or at the first evaluation of each step and kept
//              through its stages
//   viscosity = "mean" (default: Pi_ij from v_ij . x_ij) | "limited": from the velocities
//              reconstructed to the pair's midpoint with the limited linear reconstruction
//              of CRKSPH (crkReconstructedApproach, the volume-weighted kernel's velocity
//              gradient): Pi_ij vanishes in a linear velocity field and keeps its strength
//              at a shock
//   adjust_switch = "always" (default: Phi_ij on every pair) | "approach" (only on an
//              approaching pair, v_ij . x_ij < 0) | "approach-within" (between two matters
//              always, within a matter on approach) | "interface" (between two matters only)
//   adjust_work = "exchange" (default) | "none" (energy = "compatible"): Phi's share of the
//              energy, -(1/2) a_ij . Phi_ij to each side (an exchange that sums to zero over
//              the pair, and that heats a light particle by a heavy neighbour's force), or
//              none: the continuity equation keeps Phi, the energy equation does not
//   heat_switch = "always" (default: zeta as printed) | "convergence" (the g1 h c part
//              dropped: H only where the flow converges, g2 h^2 (|div v| - div v)) |
//              "approach" (H_ij only on an approaching pair)
//   pair_state = "mean" (default: Pi and Phi as above) | "riemann" | "riemann-interface":
//              on every pair, or on pairs of two matters, the acoustic Riemann state replaces
//              Pi and Phi: v_ij + Phi_ij -> 2 (v_i - v*_ij), p_j + Pi_ij -> 2 P*_ij - p_i
//              (physics/common/AcousticRiemann.hpp)
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "physics/common/MatterPairFactors.hpp"
#include "physics/common/ReproducingKernel.hpp"
#include "physics/pecm/PecmReading.hpp"

namespace pecm {

template <int D>
class PecmHydro final : public PhysicsModule<D> {
 public:
  explicit PecmHydro(const RunSetup<D>& setup);
  static constexpr const char* kName = "pecm-hydro";
  std::string name() const override { return kName; }
  FieldSet reads() const override;
  FieldSet writes() const override {
    return {Field::Acceleration, Field::DensityRate, Field::EnergyRate};
  }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return stableStep_; }
  void beginStep() override { correctionsStale_ = true; }
  long fallbacks() const;

 private:
  // One sweep per kernel and order (the reproducing kernels' fixed sizes); the readings are
  // run-time branches on members that do not change during the sweep.
  template <class K, int Order>
  void sweep(StageContext<D>& s, const ReproducingKernel<D, Order>& volumeRk,
             const ReproducingKernel<D, Order>& massRk);

  PecmReading reading_;
  bool correctionsStale_ = true;
  std::size_t correctedOwners_ = 0;
  double etaCrit_ = 1.0 / 1.5, etaFold_ = 0.2 / 1.5;  // the limiter's fold (CrkHydro's)
  std::vector<Eigen::Matrix<double, D, D>> gradV_;    // dv_a / dx_b, real then ghost
  MatterPairFactors factors_;
  bool heat_ = false;
  bool adjust_ = false;
  bool summation_ = false;  // density by summation: no continuity rate
  std::vector<double> zeta_;
  ReproducingKernel<D, 1> volume1_, mass1_;
  ReproducingKernel<D, 2> volume2_, mass2_;
  StepLimit stableStep_;
};

}  // namespace pecm
