#pragma once
// A physics module (Spheral's Physics package interface): it declares the fields it reads and
// writes, adds its contribution to the rates in evaluate(), and may limit the time step.
// The scheduler calls each module once per stage (one virtual call per module, never per pair).
//
// The contract (after SUNDIALS' sundials_nvector.h), for built-in modules and plugins alike:
// MUST
//   - static constexpr const char* kName, returned by name(): the registered name, declared
//     once (Catalog::addModule<Impl>), kebab-case, unique in the catalog;
//   - a constructor from const RunSetup<D>& that reads and validates every option it uses
//     (bad input is an InputError naming file, line and key: SceneNode::fail);
//   - reads() and writes(): every field evaluate() reads beyond the state and every field
//     or rate it writes. The scheduler orders modules by them (a writer before its readers)
//     and allocates a derived field only when some module writes it;
//   - evaluate(StageContext<D>&): only ADD to the rates (dx, dv, drho, de, dExternal; zeroed
//     before the first module), and write only the derived fields it declares; the state
//     (x, v, rho, e of the stage) is read-only, except the density under density summation,
//     which its module writes through the ghost set;
//   - hold no particle index from one stage to the next across a mass transfer or a restart
//     (the cloud is regrouped; StageContext::id holds the stable ids).
// OPTIONAL (defaults below)
//   - stableTimeStep(): the largest stable step at Courant number 1 from the last evaluation;
//   - timePart(): Implicit puts the module's rates into ARKODE's implicit part (IMEX);
//   - transferMatter() and transfer(): moving particles to another matter at a step's end;
//   - report(): one line about the whole run, printed at its end (counts a user should see,
//     such as solves that hit a bound);
//   - evaluatesSubsets(): true if evaluate() gives the rates of StageContext::active (all
//     particles' when it is empty) from the others' state as it stands, and writes
//     StageContext::ownStep for them if it limits the step; the individual-step integrator
//     runs only methods whose modules all do.
// Threading: evaluate() is called from one thread; a module may run its loops on all threads
// with parallelFor / parallelForLimit (framework/base/Parallel.hpp), each particle i written
// by the one thread that owns it (no atomics on rates), and must give the same result on any
// thread count (sums in a fixed order per particle). No call of the module's may allocate or
// dispatch virtually per particle pair.
#include <cstdint>
#include <string>

#include "framework/base/StepLimit.hpp"
#include "framework/module/Fields.hpp"
#include "framework/module/StageContext.hpp"

namespace pecm {

// Which part of ARKODE's additive Runge-Kutta method a module's rates belong to: explicit
// (ERKStep alone when no module is implicit) or implicit (ARKStep's IMEX splitting; stiff
// terms such as heat conduction, solved by Newton with a matrix-free Krylov solver).
enum class TimePart { Explicit, Implicit };

template <int D>
class PhysicsModule {
 public:
  virtual ~PhysicsModule() = default;
  virtual std::string name() const = 0;
  virtual FieldSet reads() const = 0;
  virtual FieldSet writes() const = 0;
  virtual void evaluate(StageContext<D>& stage) = 0;
  // Largest stable step at Courant number 1 from the latest evaluation (+inf: no limit).
  virtual StepLimit stableTimeStep() const { return {}; }
  virtual TimePart timePart() const { return TimePart::Explicit; }
  // Mass transfer between matters, at the end of each accepted step at time t: sets matter[i]
  // of the real particles (id: their stable ids, n of them) that change matter now, and returns
  // true if any did; the run then regroups the cloud by matter. None by default.
  virtual bool transferMatter(double /*t*/, const std::int64_t* /*id*/, std::int32_t* /*matter*/,
                              std::size_t /*n*/) {
    return false;
  }
  // What transferMatter moves, for the module graph (empty: nothing).
  virtual std::string transfer() const { return {}; }
  // A line about the run so far (empty: nothing to say).
  virtual std::string report() const { return {}; }
  // True if evaluate() honours StageContext::active and ownStep (individual time steps).
  virtual bool evaluatesSubsets() const { return false; }
  // Called before each step of the integrator (not before its stages): a module that keeps
  // state through a step (PECM's corrections under corrections = "per-step") refreshes it at
  // the next evaluation.
  virtual void beginStep() {}
};

}  // namespace pecm
