#pragma once
// Module "gsph-hydro": the momentum and energy equations of Godunov SPH (method "gsph"), a
// pairwise Riemann problem in place of artificial viscosity (GsphPairPhysics.hpp), on the
// number density, h and Omega that "gsph-density" solves each stage (GradhDensity.hpp):
//   m_i dv_i/dt = - sum_j P*_ij (B_i F_i + B_j F_j) r_hat,
//   m_i du_i/dt =   sum_j P*_ij (B_i F_i + B_j F_j) (U*_ij - u_i),   B_i = V_i^2 / Omega_i.
// Second order: before the pair sweep, each particle's gradients of p and v by the
// linearly exact (CSPM) estimate with its own kernel,
//   grad q_i = A_i^-1 sum_j V_j (q_j - q_i) grad_i W(r_ij, h_i),
//   A_i = sum_j V_j grad_i W(r_ij, h_i) (x_j - x_i)^T,
// reconstruct p and u = v . s of each side to the pair's midpoint, limited per pair
// (limitedIncrement; rho and c stay each particle's own); a singular A_i (an isolated particle)
// takes zero gradients (first order) and is counted (report()). A pair interacts when r_ij <
// support max(h_i, h_j). Options ([gsph]):
//   riemann = "hllc"         the pair's solver: "hllc" or "acoustic"
//   limiter = "minmod"       the reconstruction's limiter: "minmod", "van-leer" or "none"
//                            (first order: each side's own state)
//   work_split = "energy-weighted"  how a pair's work -F_ij . v_ij = P* G v_ij . r_hat is shared:
//                            "contact", i's share -F_ij . (v_i - v*) (Cha & Whitworth 2003), or
//                            "energy-weighted", CRKSPH's split (crkWorkShare, CrkPairPhysics.hpp,
//                            w = 0.1 of the smaller energy), whose colder particle's share of a
//                            cooling pair's work falls with its own energy
// Time step: h_i / max_j v_sig,ij, v_sig = c_i + c_j - min(w_ij, 0) (w = v_ij . r_hat), and
// sqrt(h_i / |a_i|).
#include <string>
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "physics/gsph/GsphPairPhysics.hpp"

namespace pecm {

template <int D>
class GsphHydro final : public PhysicsModule<D> {
 public:
  explicit GsphHydro(const RunSetup<D>& setup);
  static constexpr const char* kName = "gsph-hydro";
  std::string name() const override { return kName; }
  FieldSet reads() const override;
  FieldSet writes() const override { return {Field::Acceleration, Field::EnergyRate}; }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return stableStep_; }
  // "G of S gradients without a linear estimate (first order there)".
  std::string report() const override;

 private:
  template <class K>
  void gradients(const StageContext<D>& s);
  template <class K>
  void sweep(StageContext<D>& s);

  GsphSolver solver_ = GsphSolver::Hllc;
  GsphLimiter limiter_ = GsphLimiter::Minmod;
  bool energyWeighted_ = true;
  Field omega_;
  std::vector<double> B_;      // V^2 / Omega, real then ghost
  std::vector<double> gradP_;  // D per particle, real then ghost
  std::vector<double> gradV_;  // D x D per particle (d v_a / d x_b at D a + b)
  long estimates_ = 0;
  long singular_ = 0;
  StepLimit stableStep_;
};

}  // namespace pecm
