#pragma once
// Exceptions that map onto the command line's exit codes (contract: 2 bad input, 3 unstable run).
#include <stdexcept>
#include <string>

namespace pecm {

// Bad input: a scene, an option or a plugin. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run became unstable or non-physical (NaN, negative density, ...). Exit code 3.
class UnstableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A state that is not physical (negative density, c^2 < 0, NaN) at a stage or at the end of a
// step: the integrator retries the step with half the step size before giving up.
class NonPhysicalStateError : public UnstableError {
 public:
  using UnstableError::UnstableError;
};

// The stable time step is zero or not finite (a kind of instability, exit code 3).
class StepCollapseError : public UnstableError {
 public:
  using UnstableError::UnstableError;
};

// The run was stopped by a signal (SIGINT, SIGTERM) after finishing its step and writing a final
// snapshot. Exit code 128 + signal (130, 143).
class InterruptedError : public std::runtime_error {
 public:
  InterruptedError(const std::string& what, int signal)
      : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace pecm
