#include "framework/time/LeapfrogIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/time/ButcherTables.hpp"

namespace pecm {

LeapfrogIntegrator::LeapfrogIntegrator(double* state, std::size_t size, std::size_t positions,
                                       double t0, const IntegratorSettings& settings, Rhs rhs,
                                       StableStep stableStep, Validate validate)
    : TimeIntegrator(t0),
      y_(state),
      size_(size),
      positions_(positions),
      cfl_(settings.cfl),
      rhs_(std::move(rhs)),
      stableStep_(std::move(stableStep)),
      validate_(std::move(validate)),
      f_(size),
      drift_(positions),
      driftStart_(positions),
      start_(size),
      fStart_(size),
      half_(size) {
  if (2 * positions_ > size_) throw std::logic_error("LeapfrogIntegrator: state too short");
  checkCfl(settings);
  if (settings.step != "cfl") {
    throw InputError(settings.typeWhere +
                     ": \"leapfrog\" takes fixed steps (integrator.step = \"cfl\"), not \"" +
                     settings.step + "\"");
  }
}

std::string LeapfrogIntegrator::describe() const {
  return "leapfrog (kick-drift-kick, one right-hand side per step, order 2)";
}

void LeapfrogIntegrator::evaluate(double t) {
  rhs_(t, y_, f_.data());
  ++evaluations_;
  // The position rate beyond the velocity of the evaluated state (0 unless XSPH smooths it).
  for (std::size_t i = 0; i < positions_; ++i) drift_[i] = f_[i] - y_[positions_ + i];
}

double LeapfrogIntegrator::step(double tStop) {
  if (!haveRates_) {
    evaluate(t_);
    haveRates_ = true;
  }
  double dt = cfl_ * stableStep_(t_, y_);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::ostringstream s;
    s << "the stable time step is " << dt << " at t = " << t_ << " s";
    throw StepCollapseError(s.str());
  }
  dt = std::min(dt, tStop - t_);
  std::copy(y_, y_ + size_, start_.begin());
  fStart_ = f_;
  driftStart_ = drift_;
  for (int halvings = 0;; ++halvings) {
    try {
      attempt(dt, dt == tStop - t_ ? tStop : t_ + dt);
      break;
    } catch (const NonPhysicalStateError&) {
      std::copy(start_.begin(), start_.end(), y_);
      f_ = fStart_;
      drift_ = driftStart_;
      if (halvings == kMaxHalvings) throw;
      ++rejected_;
      dt *= 0.5;
    }
  }
  // The stop time is met exactly, not up to the round-off of a sum of steps.
  t_ = dt == tStop - t_ ? tStop : t_ + dt;
  lastStep_ = dt;
  ++steps_;
  return t_;
}

void LeapfrogIntegrator::attempt(double dt, double t) {
  const std::size_t P = positions_;
  const double halfDt = 0.5 * dt;
  const double* f = fStart_.data();
  for (std::size_t i = P; i < size_; ++i) half_[i] = start_[i] + halfDt * f[i];
  for (std::size_t i = 0; i < P; ++i) y_[i] = start_[i] + dt * (half_[P + i] + driftStart_[i]);
  for (std::size_t i = P; i < size_; ++i) y_[i] = half_[i] + halfDt * f[i];
  evaluate(t);
  for (std::size_t i = P; i < size_; ++i) y_[i] = half_[i] + halfDt * f_[i];
  if (validate_) validate_(t, y_);
}

}  // namespace pecm
