#pragma once
// A physics module (Spheral's Physics package interface): it declares the fields it reads and
// writes, adds its contribution to the rates in evaluate(), and may limit the time step.
// The scheduler calls each module once per stage (one virtual call per module, never per pair).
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
};

}  // namespace pecm
