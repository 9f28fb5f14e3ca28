#include "framework/time/ArkodeIntegrator.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/time/ButcherTables.hpp"
#include "framework/time/ParallelVectorOps.hpp"

#include "framework/base/Communicator.hpp"
#ifdef PECM_WITH_MPI
#include <nvector/nvector_parallel.h>
#endif

namespace pecm {

bool erkStepTakesForFsal(ARKodeButcherTable table) {
  const int s = table->stages;
  if (s < 2 || std::abs(table->c[s - 1] - 1.0) > 1e-10) return false;
  for (int j = 0; j < s; ++j) {
    if (std::abs(table->b[j] - table->A[s - 1][j]) > 1e-10) return true;  // not FSAL
  }
  return false;
}

ArkodeIntegrator::ArkodeIntegrator(double* state, std::size_t size, double t0,
                                   const IntegratorSettings& settings, Rhs rhs,
                                   StableStep stableStep, Validate validate, Rhs implicitRhs)
    : TimeIntegrator(t0),
      settings_(settings),
      rhs_(std::move(rhs)),
      implicitRhs_(std::move(implicitRhs)),
      stableStep_(std::move(stableStep)),
      validate_(std::move(validate)) {
  checkCfl(settings_);  // before the table is allocated: a throw here leaks nothing
  table_ = makeButcherTable(settings_.table);
  if (!table_) checkButcherTable(settings_.table, settings_.tableWhere);  // throws: unknown name
  order_ = table_->q;
  if (settings_.step == "adaptive" && table_->d == nullptr) {
    ARKodeButcherTable_Free(table_);
    throw InputError("integrator.table: '" + settings_.table +
                     "' has no embedded error estimate; step = \"adaptive\" needs one (e.g. "
                     "ARKODE_BOGACKI_SHAMPINE_4_2_3), or use step = \"cfl\"");
  }
#ifdef PECM_WITH_MPI
  // A distributed run: each rank's part of one vector, whose norms and dot products (adaptive
  // steps, GMRES) reduce over all ranks.
  if (Communicator::world().distributed()) {
    comm_ = MPI_COMM_WORLD;
    check(SUNContext_Create(&comm_, &context_), "SUNContext_Create");
    const auto global = Communicator::world().sum(static_cast<std::int64_t>(size));
    y_ = N_VMake_Parallel(comm_, static_cast<sunindextype>(size), static_cast<sunindextype>(global),
                          state, context_);
    if (!y_) throw std::runtime_error("N_VMake_Parallel failed");
  }
#endif
  if (!y_) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    y_ = N_VMake_Serial(static_cast<sunindextype>(size), state, context_);
    if (!y_) throw std::runtime_error("N_VMake_Serial failed");
    installParallelVectorOps(y_);  // before any clone: clones copy the operations
  }
  start_ = N_VClone(y_);
  if (!start_) throw std::runtime_error("N_VClone failed");
  arkStep_ = imex() || erkStepTakesForFsal(table_);
  if (imex()) {
    memory_ = ARKStepCreate(&ArkodeIntegrator::rhsTrampoline, &ArkodeIntegrator::implicitTrampoline,
                            t0, y_, context_);
    if (!memory_) throw std::runtime_error("ARKStepCreate failed");
    order_ = 3;
    check(ARKStepSetUserData(memory_, this), "ARKStepSetUserData");
    check(ARKStepSetTableNum(memory_, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ARK324L2SA_ERK_4_2_3),
          "ARKStepSetTableNum");
    check(ARKStepSetMaxNumSteps(memory_, settings_.maxSteps), "ARKStepSetMaxNumSteps");
    check(ARKStepSetErrFile(memory_, nullptr), "ARKStepSetErrFile");
    // The Newton iteration's tolerances (and the step's, when adaptive).
    check(ARKStepSStolerances(memory_, settings_.rtol, settings_.atol), "ARKStepSStolerances");
    linearSolver_ = SUNLinSol_SPGMR(y_, SUN_PREC_NONE, kKrylovDimension, context_);
    if (!linearSolver_) throw std::runtime_error("SUNLinSol_SPGMR failed");
    check(ARKStepSetLinearSolver(memory_, linearSolver_, nullptr), "ARKStepSetLinearSolver");
    check(ARKStepSetLinear(memory_, 1), "ARKStepSetLinear");
    if (settings_.step == "adaptive") {
      check(ARKStepSetStabilityFn(memory_, &ArkodeIntegrator::stabilityTrampoline, this),
            "ARKStepSetStabilityFn");
      check(ARKStepSetCFLFraction(memory_, settings_.cfl), "ARKStepSetCFLFraction");
    }
    return;
  }
  if (arkStep_) {
    // ARKStep with the explicit table only: its end-of-step right-hand side is recomputed
    // unless the table really is first-same-as-last.
    memory_ = ARKStepCreate(&ArkodeIntegrator::rhsTrampoline, nullptr, t0, y_, context_);
    if (!memory_) throw std::runtime_error("ARKStepCreate failed");
    check(ARKStepSetUserData(memory_, this), "ARKStepSetUserData");
    check(ARKStepSetTables(memory_, table_->q, table_->p, nullptr, table_), "ARKStepSetTables");
    check(ARKStepSetMaxNumSteps(memory_, settings_.maxSteps), "ARKStepSetMaxNumSteps");
    check(ARKStepSetErrFile(memory_, nullptr), "ARKStepSetErrFile");
    if (settings_.step == "adaptive") {
      check(ARKStepSStolerances(memory_, settings_.rtol, settings_.atol), "ARKStepSStolerances");
      check(ARKStepSetStabilityFn(memory_, &ArkodeIntegrator::stabilityTrampoline, this),
            "ARKStepSetStabilityFn");
      check(ARKStepSetCFLFraction(memory_, settings_.cfl), "ARKStepSetCFLFraction");
    }
    return;
  }
  memory_ = ERKStepCreate(&ArkodeIntegrator::rhsTrampoline, t0, y_, context_);
  if (!memory_) throw std::runtime_error("ERKStepCreate failed");
  check(ERKStepSetUserData(memory_, this), "ERKStepSetUserData");
  check(ERKStepSetTable(memory_, table_), "ERKStepSetTable");
  check(ERKStepSetMaxNumSteps(memory_, settings_.maxSteps), "ERKStepSetMaxNumSteps");
  check(ERKStepSetErrFile(memory_, nullptr), "ERKStepSetErrFile");
  if (settings_.step == "adaptive") {
    check(ERKStepSStolerances(memory_, settings_.rtol, settings_.atol), "ERKStepSStolerances");
    check(ERKStepSetStabilityFn(memory_, &ArkodeIntegrator::stabilityTrampoline, this),
          "ERKStepSetStabilityFn");
    check(ERKStepSetCFLFraction(memory_, settings_.cfl), "ERKStepSetCFLFraction");
  }
}

int ArkodeIntegrator::setFixedStep(double dt) {
  return arkStep_ ? ARKStepSetFixedStep(memory_, dt) : ERKStepSetFixedStep(memory_, dt);
}

int ArkodeIntegrator::evolve(double tout, double* t) {
  return arkStep_ ? ARKStepEvolve(memory_, tout, y_, t, ARK_ONE_STEP)
                  : ERKStepEvolve(memory_, tout, y_, t, ARK_ONE_STEP);
}

int ArkodeIntegrator::resetTo(double t) {
  return arkStep_ ? ARKStepReset(memory_, t, y_) : ERKStepReset(memory_, t, y_);
}

const char* ArkodeIntegrator::flagName(int flag) const {
  return arkStep_ ? ARKStepGetReturnFlagName(flag) : ERKStepGetReturnFlagName(flag);
}

std::string ArkodeIntegrator::describe() const {
  if (imex()) {
    return "ARKStep IMEX, ARK3(2)4L[2]SA (order 3), implicit part by Newton (linear) with "
           "matrix-free GMRES (Krylov dimension " +
           std::to_string(kKrylovDimension) + ")";
  }
  if (arkStep_) {
    return "ARKStep (explicit), table " + settings_.table + " (order " + std::to_string(order_) +
           "; ERKStep would reuse its last stage as the next step's first, see "
           "erkStepTakesForFsal)";
  }
  return "ERKStep, table " + settings_.table + " (order " + std::to_string(order_) + ")";
}

ArkodeIntegrator::~ArkodeIntegrator() {
  if (memory_) {
    if (arkStep_)
      ARKStepFree(&memory_);
    else
      ERKStepFree(&memory_);
  }
  if (linearSolver_) SUNLinSolFree(linearSolver_);
  if (start_) N_VDestroy(start_);
  if (y_) N_VDestroy(y_);
  if (table_) ARKodeButcherTable_Free(table_);
  if (context_) SUNContext_Free(&context_);
}

void ArkodeIntegrator::check(int flag, const char* call) const {
  if (flag < 0) {
    std::ostringstream s;
    s << call << " failed: " << flagName(flag) << " (t = " << t_ << ")";
    throw std::runtime_error(s.str());
  }
}

void ArkodeIntegrator::rethrowCallbackError() {
  if (callbackError_) {
    auto e = callbackError_;
    callbackError_ = nullptr;
    std::rethrow_exception(e);
  }
}

int ArkodeIntegrator::rhsTrampoline(double t, N_Vector y, N_Vector ydot, void* self) {
  auto* me = static_cast<ArkodeIntegrator*>(self);
  try {
    me->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  } catch (...) {
    me->callbackError_ = std::current_exception();
    return -1;
  }
}

int ArkodeIntegrator::implicitTrampoline(double t, N_Vector y, N_Vector ydot, void* self) {
  auto* me = static_cast<ArkodeIntegrator*>(self);
  try {
    me->implicitRhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  } catch (...) {
    me->callbackError_ = std::current_exception();
    return -1;
  }
}

int ArkodeIntegrator::stabilityTrampoline(N_Vector y, double t, double* hstab, void* self) {
  auto* me = static_cast<ArkodeIntegrator*>(self);
  try {
    *hstab = me->stableStep_(t, N_VGetArrayPointer(y));
    return 0;
  } catch (...) {
    me->callbackError_ = std::current_exception();
    return -1;
  }
}

double ArkodeIntegrator::step(double tStop) {
  if (settings_.step == "cfl") {
    double dt = settings_.cfl * stableStep_(t_, N_VGetArrayPointer(y_));
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      std::ostringstream s;
      s << "the stable time step is " << dt << " at t = " << t_ << " s";
      throw StepCollapseError(s.str());
    }
    dt = std::min(dt, tStop - t_);
    N_VScale(1.0, y_, start_);
    for (int halvings = 0;; ++halvings) {
      if (attemptFixedStep(dt, tStop)) break;
      std::exception_ptr failure = callbackError_;
      callbackError_ = nullptr;
      N_VScale(1.0, start_, y_);
      check(resetTo(t_), "ARKODE reset");
      if (halvings == kMaxHalvings) std::rethrow_exception(failure);
      ++rejected_;
      dt *= 0.5;
    }
  } else {
    check(arkStep_ ? ARKStepSetStopTime(memory_, tStop) : ERKStepSetStopTime(memory_, tStop),
          "ARKODE SetStopTime");
    double t = t_;
    const int flag = evolve(tStop, &t);
    rethrowCallbackError();
    if (flag < 0) {
      std::ostringstream s;
      s << "ARKODE's step failed at t = " << t_ << " s: " << flagName(flag);
      throw UnstableError(s.str());
    }
    if (validate_) validate_(t, N_VGetArrayPointer(y_));
    t_ = t;
  }
  check(
      arkStep_ ? ARKStepGetLastStep(memory_, &lastStep_) : ERKStepGetLastStep(memory_, &lastStep_),
      "ARKODE GetLastStep");
  ++steps_;
  return t_;
}

bool ArkodeIntegrator::attemptFixedStep(double dt, double tStop) {
  // No ARKODE stop time here: at a stop time ARKODE returns its dense-output interpolant, not
  // the step's own result, which would change the scheme on the last step. tout lies beyond
  // the step so that ARKODE returns the step's own result.
  check(setFixedStep(dt), "ARKODE SetFixedStep");
  double t = t_;
  const double tout = tStop + (tStop - t_) + 1.0;
  const int flag = evolve(tout, &t);
  if (callbackError_) {
    try {
      std::rethrow_exception(callbackError_);
    } catch (const NonPhysicalStateError&) {
      return false;
    } catch (...) {
      rethrowCallbackError();
    }
  }
  if (flag < 0) {
    std::ostringstream s;
    s << "ARKODE's step failed at t = " << t_ << " s: " << flagName(flag);
    throw UnstableError(s.str());
  }
  if (validate_) {
    try {
      validate_(t, N_VGetArrayPointer(y_));
    } catch (const NonPhysicalStateError&) {
      callbackError_ = std::current_exception();
      return false;
    }
  }
  t_ = t;
  return true;
}

void ArkodeIntegrator::reset() {
  check(resetTo(t_), "ARKODE reset");
}

long ArkodeIntegrator::workspaceReals() const {
  long reals = 0, integers = 0;
  if (arkStep_)
    ARKStepGetWorkSpace(memory_, &reals, &integers);
  else
    ERKStepGetWorkSpace(memory_, &reals, &integers);
  return reals;
}

long ArkodeIntegrator::rhsEvaluations() const {
  long n = 0, implicit = 0;
  if (arkStep_)
    ARKStepGetNumRhsEvals(memory_, &n, &implicit);
  else
    ERKStepGetNumRhsEvals(memory_, &n);
  return n;
}

long ArkodeIntegrator::implicitEvaluations() const {
  long explicitEvals = 0, n = 0;
  if (imex()) ARKStepGetNumRhsEvals(memory_, &explicitEvals, &n);
  return n;
}

long ArkodeIntegrator::linearIterations() const {
  long n = 0;
  if (imex()) ARKStepGetNumLinIters(memory_, &n);
  return n;
}

}  // namespace pecm
