// The scheduler on modules that only record when they run: the order by the fields they read
// and write (a stable topological order that keeps the given order where the data flow allows),
// a mutual dependency resolved by the given order, the error on a cycle, the time parts, the
// writers of a field, and the smallest stable step.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/run/Scheduler.hpp"

using namespace pecm;

namespace {

class RecordingModule final : public PhysicsModule<1> {
 public:
  RecordingModule(std::string name, FieldSet reads, FieldSet writes, std::vector<std::string>& log,
                  double dt = kInfinity, TimePart part = TimePart::Explicit)
      : name_(std::move(name)), reads_(reads), writes_(writes), log_(log), dt_(dt), part_(part) {}
  std::string name() const override { return name_; }
  FieldSet reads() const override { return reads_; }
  FieldSet writes() const override { return writes_; }
  void evaluate(StageContext<1>&) override { log_.push_back(name_); }
  StepLimit stableTimeStep() const override {
    StepLimit l;
    l.offer(dt_, 7, "test limit");
    return l;
  }
  TimePart timePart() const override { return part_; }

 private:
  std::string name_;
  FieldSet reads_, writes_;
  std::vector<std::string>& log_;
  double dt_;
  TimePart part_;
};

using Modules = std::vector<std::unique_ptr<PhysicsModule<1>>>;

template <class... Args>
void add(Modules& modules, Args&&... args) {
  modules.push_back(std::make_unique<RecordingModule>(std::forward<Args>(args)...));
}

std::vector<std::string> order(const Scheduler<1>& scheduler, std::vector<std::string>& log) {
  log.clear();
  StageContext<1> stage;
  scheduler.evaluate(stage);
  return log;
}

}  // namespace

TEST(Scheduler, RunsTheWriterOfAFieldBeforeItsReaders) {
  std::vector<std::string> log;
  Modules m;
  add(m, "hydro", FieldSet{Field::Pressure, Field::VelocityDivergence},
      FieldSet{Field::Acceleration}, log);
  add(m, "kinematics", FieldSet{Field::Velocity}, FieldSet{Field::PositionRate}, log);
  add(m, "divergence", FieldSet{Field::Velocity}, FieldSet{Field::VelocityDivergence}, log);
  add(m, "eos", FieldSet{Field::Density}, FieldSet{Field::Pressure}, log);
  const Scheduler<1> s(std::move(m));
  // hydro waits for divergence and eos; kinematics depends on nobody and keeps its place.
  EXPECT_EQ(order(s, log), (std::vector<std::string>{"kinematics", "divergence", "eos", "hydro"}));
  EXPECT_EQ(s.moduleNames(),
            (std::vector<std::string>{"kinematics", "divergence", "eos", "hydro"}));
  EXPECT_TRUE(s.written().contains(Field::Pressure));
  EXPECT_FALSE(s.written().contains(Field::Density));
}

TEST(Scheduler, KeepsTheGivenOrderOfIndependentModules) {
  std::vector<std::string> log;
  Modules m;
  for (const char* name : {"c", "a", "b"}) add(m, name, FieldSet{}, FieldSet{}, log);
  const Scheduler<1> s(std::move(m));
  EXPECT_EQ(order(s, log), (std::vector<std::string>{"c", "a", "b"}));
}

TEST(Scheduler, AMutualDependencyRunsInTheGivenOrder) {
  // density summation writes rho and reads x; a module that writes x-rates and reads rho: both
  // read what the other writes, and the one named first runs first.
  std::vector<std::string> log;
  Modules m;
  add(m, "first", FieldSet{Field::Energy}, FieldSet{Field::Density}, log);
  add(m, "second", FieldSet{Field::Density}, FieldSet{Field::Energy}, log);
  const Scheduler<1> s(std::move(m));
  EXPECT_EQ(order(s, log), (std::vector<std::string>{"first", "second"}));
}

TEST(Scheduler, ACycleOfThreeModulesIsAnErrorNamingThem) {
  std::vector<std::string> log;
  Modules m;
  add(m, "a", FieldSet{Field::Energy}, FieldSet{Field::Pressure}, log);
  add(m, "b", FieldSet{Field::Pressure}, FieldSet{Field::SoundSpeed}, log);
  add(m, "c", FieldSet{Field::SoundSpeed}, FieldSet{Field::Energy}, log);
  try {
    const Scheduler<1> s(std::move(m));
    FAIL() << "no error on a cycle";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("cycle: a b c"), std::string::npos) << e.what();
  }
}

TEST(Scheduler, EvaluatesEachTimePartAndTheWritersOfAField) {
  std::vector<std::string> log;
  Modules m;
  add(m, "eos", FieldSet{Field::Density}, FieldSet{Field::Pressure}, log, 2.0);
  add(m, "conduction", FieldSet{Field::Energy}, FieldSet{Field::EnergyRate}, log, 0.5,
      TimePart::Implicit);
  add(m, "hydro", FieldSet{Field::Pressure}, FieldSet{Field::Acceleration}, log, 1.0);
  const Scheduler<1> s(std::move(m));
  EXPECT_TRUE(s.hasImplicit());
  EXPECT_EQ(order(s, log), (std::vector<std::string>{"eos", "hydro"}));
  log.clear();
  StageContext<1> stage;
  s.evaluate(stage, TimePart::Implicit);
  EXPECT_EQ(log, (std::vector<std::string>{"conduction"}));
  log.clear();
  s.evaluateWriters(FieldSet{Field::Pressure}, stage);
  EXPECT_EQ(log, (std::vector<std::string>{"eos"}));
  // The smallest step of every module, with its particle and reason.
  const StepLimit limit = s.stableTimeStep();
  EXPECT_EQ(limit.dt, 0.5);
  EXPECT_EQ(limit.particle, 7);
  EXPECT_STREQ(limit.reason, "test limit");
  EXPECT_FALSE(s.transfersMatter());
}
