#pragma once
// The scheduler couples the physics modules of a run: it orders them so that every module runs
// after the modules that write the fields it reads (a stable topological order), evaluates the
// right-hand side in one pass per stage, and combines the modules' stable time steps.
#include <memory>
#include <string>
#include <vector>

#include "framework/module/PhysicsModule.hpp"

namespace pecm {

template <int D>
class Scheduler {
 public:
  explicit Scheduler(std::vector<std::unique_ptr<PhysicsModule<D>>> modules);

  // Runs every module of `part` once; the rates in `stage` must have been zeroed.
  void evaluate(StageContext<D>& stage, TimePart part = TimePart::Explicit) const {
    for (const auto& m : modules_) {
      if (m->timePart() == part) m->evaluate(stage);
    }
  }
  // True if some module is in the implicit part (the run then uses ARKStep's IMEX form).
  bool hasImplicit() const;
  // The modules that do not evaluate subsets (PhysicsModule::evaluatesSubsets), by name.
  std::vector<std::string> withoutSubsets() const;
  // Evaluates only the modules that write some of `fields` (in order).
  void evaluateWriters(const FieldSet& fields, StageContext<D>& stage) const {
    for (const auto& m : modules_) {
      if (m->writes().intersects(fields)) m->evaluate(stage);
    }
  }
  StepLimit stableTimeStep() const;
  // Every module's PhysicsModule::beginStep.
  void beginStep() const {
    for (const auto& m : modules_) m->beginStep();
  }
  // Every module's mass transfer at the end of a step (PhysicsModule::transferMatter); true if
  // some particle changed matter.
  bool transferMatter(double t, const std::int64_t* id, std::int32_t* matter, std::size_t n) const;
  // True if some module transfers mass between matters.
  bool transfersMatter() const;
  // Union of the fields written by the modules.
  FieldSet written() const;
  std::vector<std::string> moduleNames() const;
  // "name: report" of each module with something to report (PhysicsModule::report).
  std::vector<std::string> reports() const;
  // The module graph, one line per module in evaluation order: what it reads and writes and
  // which ARKODE part it is in (pecm run --explain).
  std::string explain(const FieldRegistry& fields) const;

 private:
  std::vector<std::unique_ptr<PhysicsModule<D>>> modules_;
};

extern template class Scheduler<1>;
extern template class Scheduler<2>;
extern template class Scheduler<3>;

}  // namespace pecm
