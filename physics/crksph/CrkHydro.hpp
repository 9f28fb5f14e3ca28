#pragma once
// Module "crksph-hydro": conservative reproducing-kernel SPH (Frontiere, Raskin & Owen 2017) in
// the form of METHODS.md section 7, with the linear, volume-weighted reproducing kernel
// W^R_ij = C_i^T P(x_ij) W_ij (= A_i (1 + B_i . x_ij) W_ij, physics/common/ReproducingKernel.hpp):
//   pair force   F_ij = -1/2 V_i V_j (p_i + p_j + Q_i + Q_j)(grad_i W^R_ij - grad_j W^R_ji)
//   momentum     m_i dv_i/dt = sum_j F_ij                     (F_ij = -F_ji: exact momentum)
//   energy       m_i de_i/dt = sum_j f_ij (-F_ij . v_ij)      (f_ij + f_ji = 1: exact total
//                                                              energy)
// The work split f_ij ([crksph] work_split): "equal" (1/2), or "energy-weighted" (default): with
// b_i = m_i / (m_i + m_j) and chi = sgn(W_ij) (e_j - e_i) / (|e_j - e_i| + w (|e_i| + |e_j|)),
//   f_ij = b_i + chi (1 - b_i)  (chi > 0),   f_ij = b_i (1 + chi)  (chi <= 0),
// so heating goes to the colder and cooling to the hotter particle (Spheral's compatible
// split, made dimensionless by the width w = [crksph] split_width, 0.1), in proportion to mass
// when the energies are equal. [crksph] split_scale = "smaller" puts w min(|e_i|, |e_j|) in
// place of w (|e_i| + |e_j|): the colder particle's share of a cooling pair's work then falls
// with its own energy (Sedov's cold gas beside the hot spot; docs/methods.md).
//   mass         drho_i/dt = rho_i sum_j V_j v_ij . grad_i W^R_ij (none under density summation)
// with the viscous pressures of each side (PySPH's crksph.py):
//   Q_i = rho_i (-C_l c_i mu_i + C_q mu_i^2),  mu_i = min(0, v_ij . eta_i / (eta_i^2 + eps^2)),
//   eta_i = x_ij / h_i,  C_l = 2, C_q = 1, eps^2 = 0.01  ([crksph] cl, cq).
// [crksph] pair_state = "mean" (default) | "riemann" | "riemann-interface" (pairs of two
// matters): the acoustic Riemann state (physics/common/AcousticRiemann.hpp) gives the pair
// force F_ij = -V_i V_j P*_ij (grad_i W^R_ij - grad_j W^R_ji), the work -F_ij . (v_i - v*_ij) to
// i (the two shares add up to -F_ij . v_ij: exact total energy) and v_ij -> 2 (v_i - v*_ij) in
// the mass equation; no Q on those pairs.
// The coefficients of ghosts come from their sources (mirrored across walls).
// [crksph] reconstruction = "limited" | "none" (default): with "limited" the viscosity sees
// the velocities reconstructed to the pair's midpoint (Frontiere, Raskin & Owen 2017, section
// 2.3; Spheral's CRKSPHMonaghanGingoldViscosity):
//   v_i -> v_i - phi_ij (dv_i) x_ij / 2,   v_j -> v_j + phi_ij (dv_j) x_ij / 2,
//   dv_i = sum_j V_j (v_j - v_i) (x) grad_i W^R_ij  (exact for linear velocity fields),
//   phi_ij = 4 r / (1 + r)^2 (van Leer), r = min(g_i / g_j, g_j / g_i), g = x_ij . dv x_ij,
//   phi_ij = 0 where g_i g_j <= 0, and phi_ij times exp(-((eta_ij - eta_c) / eta_f)^2) where
//   eta_ij = r_ij / max(h_i, h_j) < eta_c = 1 / h_over_dx (eta_f = eta_c / 5),
// so that Q vanishes in smooth (linear) flow and keeps its full strength at a shock.
// Not included: the heat flux of the matters' factors (CRKSPH has none).
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "physics/common/PairState.hpp"
#include "physics/common/ReproducingKernel.hpp"

namespace pecm {

template <int D>
class CrkHydro final : public PhysicsModule<D> {
 public:
  explicit CrkHydro(const RunSetup<D>& setup);
  static constexpr const char* kName = "crksph-hydro";
  std::string name() const override { return kName; }
  FieldSet reads() const override {
    return {Field::Position, Field::Velocity, Field::Density,
            Field::Energy,   Field::Pressure, Field::SoundSpeed};
  }
  FieldSet writes() const override {
    return {Field::Acceleration, Field::DensityRate, Field::EnergyRate};
  }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return stableStep_; }
  long fallbacks() const { return rk_.fallbacks(); }

 private:
  // One sweep per kernel; the options are run-time branches on members that do not change
  // during the sweep. The pair interaction is CrkPairPhysics.hpp's.
  template <class K>
  void sweep(StageContext<D>& s);

  double cl_ = 2.0, cq_ = 1.0;
  bool energyWeighted_ = true;
  double splitWidth_ = 0.1;
  bool splitOfSmaller_ = false;  // split_scale = "smaller"
  bool reconstruct_ = false;     // reconstruction = "limited"
  bool summation_ = false;       // density by summation: no continuity rate
  double etaCrit_ = 1.0 / 1.5, etaFold_ = 0.2 / 1.5;
  std::vector<Eigen::Matrix<double, D, D>> gradV_;  // dv_a / dx_b, real then ghost
  PairState pairState_ = PairState::Mean;
  ReproducingKernel<D, 1> rk_;
  StepLimit stableStep_;
};

}  // namespace pecm
