#pragma once
// Fluid: a substantial matter without strength, described by its EOS and modularizing factors.
// What is special to a fluid is that it cannot sustain much tension. Two choices:
//   negative_pressure = "allow"    (default) the EOS pressure as it is, tension included: the
//                                  paper's literal model;
//   negative_pressure = "cavitate" the pressure is floored at p_cavitation (default 0 Pa): the
//                                  fluid cavitates instead of pulling; the sound speed is the
//                                  EOS's at the same state, or 0 where the EOS has none.
//
// Usage: [[matter]] class = "fluid"  ... negative_pressure = "cavitate"  p_cavitation = 0.0
#include "framework/core/SubstantialMatter.hpp"

namespace pecm {

class Fluid final : public SubstantialMatter {
 public:
  Fluid(const SceneNode& node, const BuildContext& context);
  std::string describe() const override;
  double pressureFloor() const override { return cavitate_ ? pCavitation_ : -kInfinity; }
  void updateState(std::span<const double> rho, std::span<const double> e, std::span<double> p,
                   std::span<double> c) const override;

 private:
  bool cavitate_ = false;
  double pCavitation_ = 0.0;
};

}  // namespace pecm
