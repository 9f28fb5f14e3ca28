#pragma once
// Module "density-summation": the SPH density by summation (Monaghan 1992, eq. 2.7),
//   rho_i = m_i W(0, h_i) + sum_j m_j W(r_ij, h_ij),
// selected by `discretization.density = "summation"` instead of the continuity equation (the
// paper's eq. 1). It replaces the stage density that every later module reads (real particles
// and ghosts); the continuity rate is then zero and the run sets the state's rho from the
// summation after every step, so snapshots show the summed density.
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

template <int D>
class DensitySummation final : public PhysicsModule<D> {
 public:
  explicit DensitySummation(const RunSetup<D>&) {}
  static constexpr const char* kName = "density-summation";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Position}; }
  FieldSet writes() const override { return {Field::Density}; }
  void evaluate(StageContext<D>& s) override;

 private:
  std::vector<double> rho_;
};

}  // namespace pecm
