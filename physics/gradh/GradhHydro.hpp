#pragma once
// Module "sph-gradh-hydro": the momentum and energy equations of grad-h SPH (method
// "sph-gradh"), the conservative variable-h SPH of Springel & Hernquist (2002) and Price
// (2012) as SWIFT's "Minimal" scheme writes it, on the density, h, Omega, div v and curl v
// that GradhDensity solves each stage:
//   dv_i/dt = - sum_j m_j [ P_i/(Omega_i rho_i^2) grad_i W(r_ij, h_i)
//                         + P_j/(Omega_j rho_j^2) grad_i W(r_ij, h_j) + Pi_ij grad_i Wbar_ij ]
//   du_i/dt =   P_i/(Omega_i rho_i^2) sum_j m_j v_ij . grad_i W(r_ij, h_i)
//             + 1/2 sum_j m_j Pi_ij v_ij . grad_i Wbar_ij + conduction,
// the pair terms being GradhPairPhysics.hpp's. A pair interacts when r_ij < support max(h_i,
// h_j) (each side's kernel vanishes beyond its own support). No continuity rate: the density
// is summed.
// Options ([sph-gradh]):
//   alpha = 0.8      viscosity coefficient (Monaghan 1997 signal-velocity form)
//   beta = 3.0       its signal-velocity coefficient
//   balsara = true   alpha_i = alpha f_i, f_i = |div v_i| / (|div v_i| + |curl v_i| + 1e-4 c_i/h_i)
//                    (Balsara 1995): the viscosity fades in shear flows (in 1D f_i = 1 in any
//                    flow with |div v| >> 1e-4 c/h)
//   alpha_u = 0.0    Price's (2008) artificial conductivity (0: off)
// Time step: h_i / max_j v_sig,ij (v_sig of signalViscosity, at least 2 c_i), and
// sqrt(h_i / |a_i|).
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"
#include "physics/gradh/GradhPairPhysics.hpp"

namespace pecm {

template <int D>
class GradhHydro final : public PhysicsModule<D> {
 public:
  explicit GradhHydro(const RunSetup<D>& setup);
  static constexpr const char* kName = "sph-gradh-hydro";
  std::string name() const override { return kName; }
  FieldSet reads() const override;
  FieldSet writes() const override { return {Field::Acceleration, Field::EnergyRate}; }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return stableStep_; }
  bool evaluatesSubsets() const override { return true; }

 private:
  template <class K>
  void sweep(StageContext<D>& s);
  // A_j = P_j / (Omega_j rho_j^2) and alpha_j of every particle, real then ghost.
  void prepare(const StageContext<D>& s);

  GradhPairOptions options_;
  double alpha_ = 0.8;
  bool balsara_ = true;
  Field omega_, curl_;
  std::vector<double> A_, alphaI_, invH_;  // invH_: 1 / h_j
  StepLimit stableStep_;
};

}  // namespace pecm
