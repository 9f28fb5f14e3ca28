#pragma once
// Module "heat-conduction": Fourier conduction, rho c_v dT/dt = div(k grad T), in the SPH form
// of Cleary & Monaghan (1999, eq. 9):
//   de_i/dt = sum_j (4 m_j / (rho_i rho_j)) (k_i k_j / (k_i + k_j)) (T_i - T_j)
//             (x_ij . grad_i W_ij) / (r_ij^2 + eta^2),     T = e / c_v,  eta = eta_h h_ij,
// whose harmonic mean of k carries the flux across a contact of two conductivities; the pair
// term is antisymmetric, so the conducted energy is conserved to round-off. Cleary & Monaghan
// print eta_h = 0.1; that biases the diffusivity by about eta^2 / dx^2 = 2 % at h = 1.5 dx at
// every resolution (the Gaussian pulse's L1 stops falling at dx = 0.02), so the default is
// eta_h = 0.01 (option `eta`; docs/multiphysics.md).
// Normalisation (option `correction`, default "normalized"): at a fixed h / dx the lattice sum
// S_i = -(1/D) sum_j V_j r_ij^2 F_ij, F_ij = (x_ij . grad_i W_ij) / (r_ij^2 + eta^2), which the
// continuum makes 1, is 0.988 for the cubic spline at h = 1.5 dx in 1D: the printed form's
// diffusivity is 1.2 % low at every resolution and its error stops falling. "normalized"
// multiplies each pair by 2 / (S_i + S_j), exact for quadratic T on a lattice and still
// antisymmetric (conservative); "none" is Cleary & Monaghan's form as printed.
// Stiff: its explicit step limit falls with h^2. On a lattice with the cubic spline at h = 1.5
// dx the operator's largest rate (the sawtooth mode) is 16 alpha / (3 h^2), alpha = k /
// (rho c_v), so SSP-RK3 (stability interval 2.51) is stable up to 0.47 h^2 / alpha; the limit
//   dt_i = C_d rho_i c_v,i h_i^2 / k_i,   C_d = kStableFactor = 0.3 (at Courant number 1),
// so it can go to ARKODE's implicit part (ARKStep's IMEX form, matrix-free GMRES), where it
// sets no step limit.
//
// Usage (one [[module]] table of a scene):
//   [[module]]
//   type = "heat-conduction"
//   integration = "implicit"              # or "explicit" (with the step limit above)
//   eta = 0.01                            # eta / h_ij (Cleary & Monaghan: 0.1)
//   correction = "normalized"             # or "none" (the form as printed)
//   conductivity = { metal = 50.0 }       # k per matter, W/(m K); 0 (no conduction) where omitted
//   heat_capacity = { metal = 450.0 }     # c_v per conducting matter, J/(kg K): T = e / c_v
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

template <int D>
class HeatConduction final : public PhysicsModule<D> {
 public:
  static constexpr double kStableFactor = 0.3;
  explicit HeatConduction(const RunSetup<D>& setup);
  static constexpr const char* kName = "heat-conduction";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Position, Field::Density, Field::Energy}; }
  FieldSet writes() const override { return {Field::EnergyRate}; }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override { return implicit_ ? StepLimit{} : limit_; }
  TimePart timePart() const override { return implicit_ ? TimePart::Implicit : TimePart::Explicit; }
  // Implicit: the smallest explicit stable step it met, to weigh against the run's steps
  // (docs/multiphysics.md, "Implicit or explicit").
  std::string report() const override;

 private:
  template <class K>
  void sweep(StageContext<D>& s);
  bool implicit_ = true;
  double eta2_ = 1e-4;  // (eta / h_ij)^2
  bool normalized_ = true;
  std::vector<double> scale_;                        // S_i, real then ghost
  std::vector<double> conductivity_, heatCapacity_;  // per matter id
  std::vector<double> temperature_;                  // per particle, real then ghost
  StepLimit limit_;
  double smallestExplicitStep_ = kInfinity;
};

extern template class HeatConduction<1>;
extern template class HeatConduction<2>;
extern template class HeatConduction<3>;

}  // namespace pecm
