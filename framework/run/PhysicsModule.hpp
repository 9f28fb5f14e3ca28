#pragma once
// A physics module (Spheral's Physics package interface): it declares the fields it reads and
// writes, adds its contribution to the rates in evaluate(), and may limit the time step.
// The scheduler calls each module once per stage (one virtual call per module, never per pair).
#include <string>

#include "framework/run/Fields.hpp"
#include "framework/run/StageContext.hpp"
#include "framework/run/StepLimit.hpp"

namespace pecm {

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
};

}  // namespace pecm
