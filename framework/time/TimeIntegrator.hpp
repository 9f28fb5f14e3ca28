#pragma once
// What the run loop needs of a time integrator: one step at a time on the particle state in
// place, never past a stop time, with its counts for the run's summary. Two implementations:
// ArkodeIntegrator (SUNDIALS ARKODE's Runge-Kutta steppers, the default) and
// LeapfrogIntegrator (kick-drift-kick with one right-hand side per step). One virtual call per
// step, none per particle.
#include <cstddef>
#include <functional>
#include <string>

namespace pecm {

class TimeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  // Largest stable step at Courant number 1 for state y (> 0).
  using StableStep = std::function<double(double t, const double* y)>;
  // Throws NonPhysicalStateError if state y is not physical.
  using Validate = std::function<void(double t, const double* y)>;
  // A step whose stages or result are not physical is retried with half the step, this often.
  static constexpr int kMaxHalvings = 10;

  virtual ~TimeIntegrator() = default;

  // Takes one step, never past tStop; the state memory holds the new state. Returns the time.
  virtual double step(double tStop) = 0;
  // Restarts from the (externally modified) state at the current time.
  virtual void reset() = 0;
  // Particles were moved by a whole period (a periodic wrap): the rates are the same, but an
  // integrator that keeps its own copy of the state must take the new one.
  virtual void wrapped() { reset(); }

  double time() const { return t_; }
  double lastStep() const { return lastStep_; }
  long steps() const { return steps_; }
  // Sets the step count (a restart continues the count of the run it continues).
  void setSteps(long steps) { steps_ = steps; }
  // Steps undone and retried with half the step (step rejection).
  long rejectedSteps() const { return rejected_; }

  virtual long rhsEvaluations() const = 0;
  // Particle right-hand sides evaluated, for n particles: each evaluation gives every
  // particle's rates unless the integrator steps particles individually.
  virtual long particleUpdates(std::size_t n) const {
    return rhsEvaluations() * static_cast<long>(n);
  }
  // Evaluations of the implicit part (0 without one) and GMRES iterations.
  virtual long implicitEvaluations() const { return 0; }
  virtual long linearIterations() const { return 0; }
  // One line for the run's summary, e.g. "ERKStep, table ssprk3 (order 3)".
  virtual std::string describe() const = 0;
  // Reals the integrator holds beside the state (state-sized vectors and the like).
  virtual long workspaceReals() const = 0;
  virtual int order() const = 0;

 protected:
  explicit TimeIntegrator(double t0) : t_(t0) {}
  double t_ = 0.0;
  double lastStep_ = 0.0;
  long steps_ = 0;
  long rejected_ = 0;
};

}  // namespace pecm
