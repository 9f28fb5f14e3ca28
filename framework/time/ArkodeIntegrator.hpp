#pragma once
// RAII wrapper of ARKODE's ERKStep whose state vector wraps the particle state in place
// (N_VMake_Serial over the caller's memory). Two step controls:
//   "cfl":      every step is dt = cfl * stableStep(t, y) (tau of the paper), no error control;
//   "adaptive": ARKODE's embedded error control with rtol/atol, capped by its stability
//               function, which returns stableStep; ARKODE's CFL fraction is set to `cfl`
//               (ARKODE's own default 0.5 is never used silently).
// Exceptions thrown by the callbacks are carried across ARKODE's C code and rethrown.
#include <exception>
#include <functional>
#include <string>

#include <cstdio>

#include <arkode/arkode_butcher.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include "framework/scene/Scene.hpp"

namespace pecm {

class ArkodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  // Largest stable step at Courant number 1 for state y (> 0).
  using StableStep = std::function<double(double t, const double* y)>;

  ArkodeIntegrator(double* state, std::size_t size, double t0, const IntegratorSettings& settings,
                   Rhs rhs, StableStep stableStep);
  ~ArkodeIntegrator();
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  // Takes one step, never past tStop; the state memory holds the new state. Returns the time.
  double step(double tStop);
  // Restarts from the (externally modified) state at the current time.
  void reset();

  double time() const { return t_; }
  double lastStep() const { return lastStep_; }
  long steps() const { return steps_; }
  long rhsEvaluations() const;
  int order() const { return order_; }

 private:
  static int rhsTrampoline(double t, N_Vector y, N_Vector ydot, void* self);
  static int stabilityTrampoline(N_Vector y, double t, double* hstab, void* self);
  void check(int flag, const char* call) const;
  void rethrowCallbackError();

  IntegratorSettings settings_;
  Rhs rhs_;
  StableStep stableStep_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  void* memory_ = nullptr;
  ARKodeButcherTable table_ = nullptr;
  std::exception_ptr callbackError_;
  double t_ = 0.0;
  double lastStep_ = 0.0;
  long steps_ = 0;
  int order_ = 0;
};

}  // namespace pecm
