#include "framework/time/ArkodeIntegrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <sstream>

#include "framework/core/Errors.hpp"
#include "framework/time/ButcherTables.hpp"
#include "framework/time/ParallelVectorOps.hpp"

namespace pecm {

ArkodeIntegrator::ArkodeIntegrator(double* state, std::size_t size, double t0,
                                   const IntegratorSettings& settings, Rhs rhs,
                                   StableStep stableStep, Validate validate)
    : settings_(settings),
      rhs_(std::move(rhs)),
      stableStep_(std::move(stableStep)),
      validate_(std::move(validate)),
      t_(t0) {
  table_ = makeButcherTable(settings_.table);
  if (!table_) {
    std::string list;
    for (const auto& n : butcherTableNames()) list += (list.empty() ? "" : ", ") + n;
    throw InputError("integrator.table: unknown Butcher table '" + settings_.table +
                     "'. Valid tables: " + list);
  }
  order_ = table_->q;
  if (settings_.step == "adaptive" && table_->d == nullptr) {
    ARKodeButcherTable_Free(table_);
    throw InputError("integrator.table: '" + settings_.table +
                     "' has no embedded error estimate; step = \"adaptive\" needs one (e.g. "
                     "ARKODE_BOGACKI_SHAMPINE_4_2_3), or use step = \"cfl\"");
  }
  check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
  y_ = N_VMake_Serial(static_cast<sunindextype>(size), state, context_);
  if (!y_) throw std::runtime_error("N_VMake_Serial failed");
  installParallelVectorOps(y_);  // before any clone: clones copy the operations
  start_ = N_VClone(y_);
  if (!start_) throw std::runtime_error("N_VClone failed");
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

ArkodeIntegrator::~ArkodeIntegrator() {
  if (memory_) ERKStepFree(&memory_);
  if (start_) N_VDestroy(start_);
  if (y_) N_VDestroy(y_);
  if (table_) ARKodeButcherTable_Free(table_);
  if (context_) SUNContext_Free(&context_);
}

void ArkodeIntegrator::check(int flag, const char* call) const {
  if (flag < 0) {
    std::ostringstream s;
    s << call << " failed: " << ERKStepGetReturnFlagName(flag) << " (t = " << t_ << ")";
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
      check(ERKStepReset(memory_, t_, y_), "ERKStepReset");
      if (halvings == kMaxHalvings) std::rethrow_exception(failure);
      ++rejected_;
      dt *= 0.5;
    }
  } else {
    check(ERKStepSetStopTime(memory_, tStop), "ERKStepSetStopTime");
    double t = t_;
    const int flag = ERKStepEvolve(memory_, tStop, y_, &t, ARK_ONE_STEP);
    rethrowCallbackError();
    if (flag < 0) {
      std::ostringstream s;
      s << "ARKODE ERKStepEvolve failed at t = " << t_ << " s: " << ERKStepGetReturnFlagName(flag);
      throw UnstableError(s.str());
    }
    if (validate_) validate_(t, N_VGetArrayPointer(y_));
    t_ = t;
  }
  check(ERKStepGetLastStep(memory_, &lastStep_), "ERKStepGetLastStep");
  ++steps_;
  return t_;
}

bool ArkodeIntegrator::attemptFixedStep(double dt, double tStop) {
  // No ARKODE stop time here: at a stop time ARKODE returns its dense-output interpolant, not
  // the step's own result, which would change the scheme on the last step. tout lies beyond
  // the step so that ARKODE returns the step's own result.
  check(ERKStepSetFixedStep(memory_, dt), "ERKStepSetFixedStep");
  double t = t_;
  const double tout = tStop + (tStop - t_) + 1.0;
  const int flag = ERKStepEvolve(memory_, tout, y_, &t, ARK_ONE_STEP);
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
    s << "ARKODE ERKStepEvolve failed at t = " << t_ << " s: " << ERKStepGetReturnFlagName(flag);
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
  check(ERKStepReset(memory_, t_, y_), "ERKStepReset");
}

long ArkodeIntegrator::workspaceReals() const {
  long reals = 0, integers = 0;
  ERKStepGetWorkSpace(memory_, &reals, &integers);
  return reals;
}

long ArkodeIntegrator::rhsEvaluations() const {
  long n = 0;
  ERKStepGetNumRhsEvals(memory_, &n);
  return n;
}

}  // namespace pecm
