#pragma once
// The largest stable time step at Courant number 1 and what sets it: the particle and the kind
// of limit (for the message of a run whose step collapses).
#include "framework/base/Types.hpp"

namespace pecm {

struct StepLimit {
  double dt = kInfinity;
  Index particle = -1;  // index in the cloud, -1: none
  const char* reason = "no limit";

  void offer(double candidate, Index i, const char* why) {
    if (candidate < dt) {
      dt = candidate;
      particle = i;
      reason = why;
    }
  }
  void offer(const StepLimit& other) { offer(other.dt, other.particle, other.reason); }
};

}  // namespace pecm
