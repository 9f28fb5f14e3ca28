#pragma once
// Module "velocity-divergence": the SPH estimate
//   div v_i = sum_j V_j (v_j - v_i) . grad_i W_ij,   V_j = m_j / rho_j,
// used by the artificial heat flux (Noh-type term g2 h^2 (|div v| - div v)).
#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

template <int D>
class VelocityDivergence final : public PhysicsModule<D> {
 public:
  explicit VelocityDivergence(const RunSetup<D>&) {}
  static constexpr const char* kName = "velocity-divergence";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Position, Field::Velocity, Field::Density}; }
  FieldSet writes() const override { return {Field::VelocityDivergence}; }
  void evaluate(StageContext<D>& s) override;
};

}  // namespace pecm
