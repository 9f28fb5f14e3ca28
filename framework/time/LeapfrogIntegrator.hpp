#pragma once
// Kick-drift-kick leapfrog with one right-hand side per step, as the reference SPH codes step
// their particles (SWIFT, Gadget; Springel 2005, MNRAS 364, eq. 23-25), on a state whose first
// `positions` entries are the coordinates and the next `positions` their velocities; every
// entry after the coordinates (velocities, density, energy, ...) is kicked:
//   p_half  = p_n + dt/2 f_p                               (kick)
//   x_{n+1} = x_n + dt (v_half + w)                        (drift)
//   p_pred  = p_half + dt/2 f_p                            (prediction for the forces)
//   f       = f(x_{n+1}, p_pred),  p_{n+1} = p_half + dt/2 f_p   (kick)
// where f_p and w = f_x - v come from the latest evaluation: w is what the position rate adds
// to the velocity (0 unless XSPH smooths it; held over the step). Second order; f at the end of
// a step, taken at the predicted state, is the next step's first kick, so that a step costs one
// evaluation.
// reset() evaluates f afresh at the current state (a restart point, a regrouping); a periodic
// wrap keeps it (the rates are the same a period away).
// Steps are dt = cfl * stableStep; a step whose evaluation or result is not physical is undone
// and retried with half the step, at most kMaxHalvings times. Explicit only: no implicit part.
#include <cstddef>
#include <string>
#include <vector>

#include "framework/scene/Scene.hpp"
#include "framework/time/TimeIntegrator.hpp"

namespace pecm {

class LeapfrogIntegrator : public TimeIntegrator {
 public:
  LeapfrogIntegrator(double* state, std::size_t size, std::size_t positions, double t0,
                     const IntegratorSettings& settings, Rhs rhs, StableStep stableStep,
                     Validate validate = {});

  double step(double tStop) override;
  void reset() override { haveRates_ = false; }
  // The state is read in place at each step and the rates do not change with a period's shift.
  void wrapped() override {}

  long rhsEvaluations() const override { return evaluations_; }
  std::string describe() const override;
  long workspaceReals() const override { return static_cast<long>(4 * size_ + 2 * positions_); }
  int order() const override { return 2; }

 private:
  // One attempt at a step dt from the saved start to time t; throws NonPhysicalStateError if
  // the evaluation or the result is not physical.
  void attempt(double dt, double t);
  void evaluate(double t);

  double* y_;
  std::size_t size_, positions_;
  double cfl_;
  Rhs rhs_;
  StableStep stableStep_;
  Validate validate_;
  std::vector<double> f_;      // the rates of the latest evaluation (the next first kick)
  std::vector<double> drift_;  // its position rates less its velocities (w)
  std::vector<double> driftStart_;
  std::vector<double> start_;   // the state at the start of the step being attempted
  std::vector<double> fStart_;  // and its first-kick rates
  std::vector<double> half_;    // the half-step kicked entries
  bool haveRates_ = false;
  long evaluations_ = 0;
};

}  // namespace pecm
