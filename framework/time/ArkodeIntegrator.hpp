#pragma once
// RAII wrapper of ARKODE's ERKStep whose state vector wraps the particle state in place
// (N_VMake_Serial over the caller's memory). With an implicit right-hand side it is ARKStep's
// additive (IMEX) Runge-Kutta method instead: the explicit rhs is the explicit part, the
// implicit one is solved by ARKODE's Newton iteration (declared linear, as heat conduction in
// T = e / c_v is) with GMRES on difference-quotient Jacobian products (matrix-free, no
// preconditioner), and the additive pair ARK3(2)4L[2]SA of Kennedy & Carpenter (order 3)
// replaces the scene's Butcher table. Two step controls:
//   "cfl":      every step is dt = cfl * stableStep(t, y) (tau of the paper), no error control;
//   "adaptive": ARKODE's embedded error control with rtol/atol, capped by its stability
//               function, which returns stableStep; ARKODE's CFL fraction is set to `cfl`
//               (ARKODE's own default 0.5 is never used silently).
// Step rejection ("cfl" control): a step whose stages or result are not physical (the callbacks
// throw NonPhysicalStateError) is undone and retried with half the step, at most kMaxHalvings
// times; the state memory then holds the step's start again.
// Exceptions thrown by the callbacks are carried across ARKODE's C code and rethrown.
// SUNDIALS 6.4's ERKStep takes every table whose last node is c_s = 1 for first-same-as-last
// and reuses its last stage's right-hand side as the next step's first, which is wrong unless
// the last row of A is b (measured: ssprk2 and ARKODE_HEUN_EULER_2_1_2 take one right-hand side
// per step, ssprk104 nine; docs/decisions.md). Such tables run on ARKStep with the explicit
// table alone, which recomputes it; every other table runs on ERKStep.
#include <exception>
#include <functional>
#include <string>

#include <cstdio>

#include <arkode/arkode_butcher.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

#include "framework/base/Communicator.hpp"
#include "framework/scene/Scene.hpp"
#include "framework/time/TimeIntegrator.hpp"

namespace pecm {

// True for a table that ERKStep of SUNDIALS 6.4 would misread as first-same-as-last: c_s = 1
// while the last row of A is not b.
bool erkStepTakesForFsal(ARKodeButcherTable table);

class ArkodeIntegrator : public TimeIntegrator {
 public:
  static constexpr int kKrylovDimension = 50;  // GMRES vectors before a restart

  ArkodeIntegrator(double* state, std::size_t size, double t0, const IntegratorSettings& settings,
                   Rhs rhs, StableStep stableStep, Validate validate = {}, Rhs implicitRhs = {});
  ~ArkodeIntegrator() override;
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  double step(double tStop) override;
  void reset() override;

  long rhsEvaluations() const override;
  long implicitEvaluations() const override;
  long linearIterations() const override;
  bool imex() const { return static_cast<bool>(implicitRhs_); }
  // "ERKStep, table NAME" or "ARKStep IMEX, ARK3(2)4L[2]SA, Newton + matrix-free GMRES".
  std::string describe() const override;
  // Reals ARKODE holds for the integration (ERKStepGetWorkSpace: its state-sized vectors).
  long workspaceReals() const override;
  int order() const override { return order_; }

 private:
  static int rhsTrampoline(double t, N_Vector y, N_Vector ydot, void* self);
  static int implicitTrampoline(double t, N_Vector y, N_Vector ydot, void* self);
  // The ERKStep or ARKStep call of the same name.
  int setFixedStep(double dt);
  int evolve(double tout, double* t);
  int resetTo(double t);
  const char* flagName(int flag) const;
  static int stabilityTrampoline(N_Vector y, double t, double* hstab, void* self);
  void check(int flag, const char* call) const;
  void rethrowCallbackError();
  // One attempt at a fixed step dt from (t_, y_); true if taken, false if not physical.
  bool attemptFixedStep(double dt, double tStop);

  IntegratorSettings settings_;
#ifdef PECM_WITH_MPI
  MPI_Comm comm_ = MPI_COMM_NULL;  // SUNContext_Create keeps a pointer to it
#endif
  Rhs rhs_;
  Rhs implicitRhs_;
  SUNLinearSolver linearSolver_ = nullptr;
  StableStep stableStep_;
  Validate validate_;
  N_Vector start_ = nullptr;  // the state at the start of the step being attempted
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  void* memory_ = nullptr;
  bool arkStep_ = false;  // ARKStep (IMEX, or an explicit table ERKStep misreads), else ERKStep
  ARKodeButcherTable table_ = nullptr;
  std::exception_ptr callbackError_;
  int order_ = 0;
};

}  // namespace pecm
