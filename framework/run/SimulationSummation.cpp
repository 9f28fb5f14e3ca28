// The density summation of a Simulation: the summed density of the accepted state, the
// smoothing lengths a summation that solves h leaves (grad-h SPH) and their settling at the
// start and after a snapshot, and the start from the scene's pressure (summation_start).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

template <int D>
void Simulation<D>::updateSummedDensity(double t) {
  if (!densitySummation_) return;
  const std::size_t n = cloud_.size();
  const RhsSummation& last = rhsSummation_;
  const bool same = last.valid && haveRates_ && last.hStart == cloud_.h &&
                    std::equal(last.x.begin(), last.x.end(), cloud_.x());
  // Every rank sums again when one must (the sum exchanges with the others).
  if (!Communicator::world().any(!same)) {
    summedRho_.assign(last.rho, last.rho + n);
    summationSolvesH_ = last.h != cloud_.h.data();
    if (summationSolvesH_) std::copy(last.h, last.h + n, cloud_.h.begin());
    return;
  }
  prepareStage(t, cloud_.state.data());
  scheduler_->evaluateWriters(FieldSet{Field::Density}, stage_);
  summedRho_.assign(stage_.rho, stage_.rho + cloud_.size());
  // A summation that solves h with the density (grad-h SPH) leaves its h with the state: the
  // snapshot's h is the one its density was summed with.
  summationSolvesH_ = stage_.h != cloud_.h.data();
  if (summationSolvesH_) std::copy(stage_.h, stage_.h + cloud_.size(), cloud_.h.begin());
}

template <int D>
void Simulation<D>::settleSmoothingLengths(double t) {
  if (!summationSolvesH_) return;
  std::vector<double> last;
  for (int pass = 0; pass < 20; ++pass) {
    last = cloud_.h;
    range_ = support_ * Communicator::world().max(*std::max_element(last.begin(), last.end()));
    neighbors_.invalidate();
    updateSummedDensity(t);
    double change = 0.0;
    for (std::size_t i = 0; i < last.size(); ++i) {
      change = std::max(change, std::abs(cloud_.h[i] - last[i]) / last[i]);
    }
    if (Communicator::world().max(change) < 1e-12) return;
  }
}

template <int D>
void Simulation<D>::resumeSolvedH(double t) {
  range_ =
      support_ * Communicator::world().max(*std::max_element(cloud_.h.begin(), cloud_.h.end()));
  updateSummedDensity(t);
}

template <int D>
void Simulation<D>::startFromPressure() {
  for (const auto* m : matterView_) {
    for (Index k = m->begin(); k < m->end(); ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      const double p0 = m->eos().pressure(cloud_.rho()[i], cloud_.e()[i]);
      const double e = m->eos().energyFromPressure(summedRho_[i], p0);
      if (!(e >= 0.0 && std::isfinite(e))) {
        std::ostringstream s;
        s << "discretization.summation_start = \"pressure\": particle " << cloud_.id[i]
          << " of matter '" << m->name() << "' has no non-negative energy for p = " << p0
          << " Pa at its summed density " << summedRho_[i] << " kg/m^3 (e = " << e
          << "); use summation_start = \"energy\"";
        throw InputError(s.str());
      }
      cloud_.e()[i] = e;
    }
  }
}

template <int D>
void Simulation<D>::startFromMass(double t) {
  const std::size_t n = cloud_.size();
  const double* rho0 = cloud_.rho();  // under summation the state's rho keeps the scene's
  constexpr int kPasses = 50;
  double deviation = 0.0;
  for (int pass = 0; pass < kPasses; ++pass) {
    deviation = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      deviation = std::max(deviation, std::abs(summedRho_[i] / rho0[i] - 1.0));
    }
    deviation = Communicator::world().max(deviation);
    if (deviation <= 1e-12) return;
    for (std::size_t i = 0; i < n; ++i) cloud_.m[i] *= rho0[i] / summedRho_[i];
    neighbors_.invalidate();  // the ghosts take the new masses
    updateSummedDensity(t);
    settleSmoothingLengths(t);
  }
  std::ostringstream s;
  s << "discretization.summation_start = \"mass\": the summed density did not reach the scene's "
       "after "
    << kPasses << " passes (largest relative difference " << deviation
    << "); use summation_start = \"pressure\" or \"energy\"";
  throw InputError(s.str());
}

template <int D>
void Simulation<D>::beginStep() {
  if (variableH_ && densitySummation_) updateSmoothingLengths(summedRho_.data());
  scheduler_->beginStep();
}

template <int D>
const double* Simulation<D>::density() const {
  return densitySummation_ ? summedRho_.data() : cloud_.rho();
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
