#pragma once
// The sweep every hydro member shares: for each real particle i (in parallel, OpenMP), the
// member's owner function sums i's pairs and returns its rates in their final form; the sweep
// adds them to the stage's rates (no continuity rate under density summation) and offers the
// time-step limits of TimeStepLimits.hpp:
//   density change 0.5 rho_i / |drho_i/dt|,  signal h_i / v_sig,i,  acceleration sqrt(h_i / |a_i|)
// The smallest over the particles is the member's stable step (at Courant number 1).
#include <algorithm>
#include <cmath>

#include "framework/base/Parallel.hpp"
#include "framework/base/StepLimit.hpp"
#include "framework/module/StageContext.hpp"
#include "physics/common/TimeStepLimits.hpp"

namespace pecm {

// What one owner's pair sums give.
template <int D>
struct OwnerRates {
  double drho = 0.0;           // drho_i/dt
  double de = 0.0;             // de_i/dt
  Vec<D> dv = Vec<D>::Zero();  // dv_i/dt
  double signal = 0.0;         // v_sig,i (monaghanSignalSpeed), 0: no signal limit
};

// One owner of the sweep, flattened: the owner function, its pair loop and the pair body become
// one function, so that the sums and the sweep's constants stay in registers (a pair loop left
// as a call reads them through its closure at every pair: +30 % per pair in 1D,
// docs/benchmarks.md).
template <int D, class Owner>
[[gnu::flatten]] inline void sweepOwner(StageContext<D>& s, bool summation, Owner& owner,
                                        std::size_t i, StepLimit& limit) {
  const Index ii = static_cast<Index>(i);
  const OwnerRates<D> r = owner(i);
  if (!summation) s.drho[i] += r.drho;
  s.de[i] += r.de;
  for (int d = 0; d < D; ++d) s.dv[D * i + d] += r.dv[d];
  StepLimit own;
  own.offer(changeLimitedStep(s.rho[i], summation ? 0.0 : r.drho), ii, "density change");
  if (r.signal > 0.0) own.offer(s.h[i] / r.signal, ii, "signal speed");
  const double a = r.dv.norm();
  if (a > 0.0) own.offer(std::sqrt(s.h[i] / a), ii, "acceleration");
  limit.offer(own);
  if (s.ownStep) s.ownStep[i] = std::min(s.ownStep[i], own.dt);
}

// owner(i) -> OwnerRates<D> for the particles i whose rates are wanted (s.active, all by
// default); each one's own limit goes to s.ownStep when the integrator asks for it.
template <int D, class Owner>
StepLimit hydroSweep(StageContext<D>& s, bool summation, Owner&& owner) {
  return parallelForLimit(s.owners(), [&](std::size_t k, StepLimit& limit) {
    sweepOwner<D>(s, summation, owner, s.owner(k), limit);
  });
}

}  // namespace pecm
