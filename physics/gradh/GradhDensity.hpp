#pragma once
// Module "gradh-density": the density and smoothing length of grad-h SPH (Springel &
// Hernquist 2002, section 2; Price 2012, section 3.2), solved together for each particle i:
//   rho_i = sum_j m_j W(r_ij, h_i)  (j = i included),   rho_i h_i^D = m_i eta^D,
// with eta = discretization.h_over_dx, by Newton-Raphson on f(h) = rho(h) - m_i (eta / h)^D
// inside a bisection bracket (a step that leaves the bracket bisects it), to
// |f| <= 1e-12 rho, or until a Newton step is below 3e-6 h (its residual is then of order
// 1e-11, and rho_i = m_i eta^D / h_i^D). From the last sums it writes the grad-h factor
//   Omega_i = 1 - (dh_i/drho_i) sum_j m_j dW(r_ij, h_i)/dh,  dh/drho = -h / (D rho),
// and the velocity divergence and curl magnitude with the same kernel,
//   div v_i = (1/rho_i) sum_j m_j (v_j - v_i) . grad_i W(r_ij, h_i),
//   |curl v_i| = |(1/rho_i) sum_j m_j (v_i - v_j) x grad_i W(r_ij, h_i)|  (0 in 1D),
// which the Balsara switch reads. Later modules see the solved h (the stage's h points to it,
// ghosts copy their source's) and the summed density, as under density summation.
// The solve reads the neighbour lists built for the step's h, which are complete for
// r < E_i - d_i - d (E_i the listed radius, d_i the particle's displacement since the build
// and d the largest): h_i is bounded there, and by discretization.max_h_over_dx; a bounded
// particle is counted (report(), printed at the run's end) and keeps the bound, and the next step's
// lists are built for it. Before the first step the run repeats the solve with lists built for its
// h until h settles (Simulation::settleSmoothingLengths).
// Registered twice: "gradh-density" weighs the sums by the masses (as above), "gsph-density"
// by one per particle, the number density of Hopkins (2013) and Saitoh & Makino (2013),
//   n_i = sum_j W(r_ij, h_i),  n_i h_i^D = eta^D,  rho_i = m_i n_i,  V_i = 1 / n_i,
// which keeps a density jump between particles of different masses on one lattice sharp
// (each particle's density is its own mass over its volume); Omega_i, div v and curl v are
// then those of n (div v_i = (1/n_i) sum_j (v_j - v_i) . grad_i W(r_ij, h_i)).
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

template <int D>
class GradhDensity final : public PhysicsModule<D> {
 public:
  // How the kernel sums weigh each neighbour.
  enum class Weights { Mass, Number };
  explicit GradhDensity(const RunSetup<D>& setup, Weights weights = Weights::Mass);
  static constexpr const char* kName = "gradh-density";
  static constexpr const char* kNumberName = "gsph-density";
  // The registered fields this module writes (Catalog: registerBuiltinPhysics).
  static constexpr const char* kOmegaField = "gradh-omega";
  static constexpr const char* kCurlField = "velocity-curl";
  std::string name() const override { return weights_ == Weights::Mass ? kName : kNumberName; }
  FieldSet reads() const override { return {Field::Position, Field::Velocity}; }
  FieldSet writes() const override {
    return {Field::Density, Field::VelocityDivergence, omega_, curl_};
  }
  void evaluate(StageContext<D>& s) override;
  // "S solves, B bounded by their lists' reach or the cap, K kernel sums per solve".
  std::string report() const override;
  bool evaluatesSubsets() const override { return true; }

  // The relative tolerance of the solve on f(h) (the 1e-10 with margin).
  static constexpr double kTolerance = 1e-12;
  // A Newton step of less than this fraction of h ends the solve without the sums at the new h:
  // the residual left is of order kLastStep^2 (the worst on sod-1d at n_left 3200: 7.5e-12 of
  // rho against the brute-force sum), within the 1e-10 asked; 1e-7 took 1.51 sums per solve
  // there, 3e-6 takes 1.21 (docs/benchmarks.md).
  static constexpr double kLastStep = 3e-6;

 private:
  template <class K>
  void solve(StageContext<D>& s);

  Weights weights_;
  double eta_ = 1.5;
  double hCap_ = 0.0;  // max_h_over_dx times dx (infinite: no cap)
  Field omega_, curl_;
  std::vector<double> h_, rho_;   // real then ghost (h), real (rho)
  std::vector<double> solvedAt_;  // the time of each real particle's last solve
  std::vector<double> ones_;      // the Number weights, real then ghost
  long solves_ = 0;
  long bounded_ = 0;
  long iterations_ = 0;
};

}  // namespace pecm
