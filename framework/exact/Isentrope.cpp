#include "framework/exact/Isentrope.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <stdexcept>

namespace pecm {

Isentrope::Isentrope(const Eos& eos, double rho, double e)
    : eos_(eos), gamma_(eos.gammaLawIndex() > 1.0 ? eos.gammaLawIndex() : 0.0) {
  start_ = at(std::log(rho), e, 0.0);
  if (!(start_.c > 0.0)) throw std::domain_error("isentrope: no sound speed at the start state");
  scaleE_ = std::max(std::abs(e), start_.c * start_.c);
  scaleW_ = start_.c;
}

IsentropePoint Isentrope::at(double lnRho, double e, double w) const {
  IsentropePoint q;
  q.rho = std::exp(lnRho);
  q.e = e;
  q.w = w;
  q.p = eos_.pressure(q.rho, e);
  const double c2 = eos_.consistentSoundSpeed2(q.rho, e);
  q.c = c2 > 0.0 ? std::sqrt(c2) : 0.0;
  return q;
}

void Isentrope::derivatives(double t, const double y[2], double dydt[2]) const {
  const double rho = std::exp(t);
  const double c2 = eos_.consistentSoundSpeed2(rho, y[0]);
  dydt[0] = eos_.pressure(rho, y[0]) / rho;
  dydt[1] = -(c2 > 0.0 ? std::sqrt(c2) : 0.0);
}

void Isentrope::rk4(double t, const double y[2], double dt, double out[2]) const {
  double k1[2], k2[2], k3[2], k4[2], z[2];
  derivatives(t, y, k1);
  for (int i = 0; i < 2; ++i) z[i] = y[i] + 0.5 * dt * k1[i];
  derivatives(t + 0.5 * dt, z, k2);
  for (int i = 0; i < 2; ++i) z[i] = y[i] + 0.5 * dt * k2[i];
  derivatives(t + 0.5 * dt, z, k3);
  for (int i = 0; i < 2; ++i) z[i] = y[i] + dt * k3[i];
  derivatives(t + dt, z, k4);
  for (int i = 0; i < 2; ++i)
    out[i] = y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

namespace {
constexpr double kVacuum = 1e-11;  // c / c_K below which the gas is taken as vacuum
constexpr double kLowest = 700.0;  // ln(rho_K / rho) at the end: rho / rho_K = 1e-304
}  // namespace

IsentropePoint Isentrope::gammaLawAt(double lnRho) const {
  const double lnR = lnRho - std::log(start_.rho);
  IsentropePoint q;
  q.rho = std::exp(lnRho);
  q.p = start_.p * std::exp(gamma_ * lnR);
  q.e = start_.e * std::exp((gamma_ - 1.0) * lnR);
  q.c = start_.c * std::exp(0.5 * (gamma_ - 1.0) * lnR);
  q.w = 2.0 * (start_.c - q.c) / (gamma_ - 1.0);
  return q;
}

Isentrope::Result Isentrope::expandGammaLaw(
    const std::function<double(const IsentropePoint&)>& event) const {
  const double t0 = std::log(start_.rho);
  // The end: c = kVacuum c_K, or the lowest density if that comes first.
  const double tEnd = std::max(t0 + 2.0 * std::log(kVacuum) / (gamma_ - 1.0), t0 - kLowest);
  const IsentropePoint end = gammaLawAt(tEnd);
  const double gEnd = event(end);
  if (gEnd < 0.0) return {end, true};
  auto g = [&](double t) { return event(gammaLawAt(t)); };
  boost::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(
      g, tEnd, t0, gEnd, event(start_), boost::math::tools::eps_tolerance<double>(52), iterations);
  return {gammaLawAt(0.5 * (a + b)), false};
}

Isentrope::Result Isentrope::expandUntil(
    const std::function<double(const IsentropePoint&)>& event) const {
  if (event(start_) >= 0.0) return {start_, false};
  if (gamma_ > 0.0) return expandGammaLaw(event);
  constexpr double kTolerance = 1e-12;
  double t = std::log(start_.rho);
  double y[2] = {start_.e, 0.0};
  const double tEnd = t - kLowest;
  // A material still in tension at 1e-8 of its density is taken as torn apart (with the linear
  // Mie-Grueneisen EOS, w grows without bound as rho -> 0 at p -> -c0^2 rho0).
  const double tTension = t - std::log(1e8);
  double dt = -1e-3;
  IsentropePoint last = start_;
  for (int guard = 0; guard < 1'000'000; ++guard) {
    double full[2], half[2], two[2];
    rk4(t, y, dt, full);
    rk4(t, y, 0.5 * dt, half);
    rk4(t + 0.5 * dt, half, 0.5 * dt, two);
    const double scaleE = std::max(scaleE_, std::abs(y[0]));
    const double err =
        std::max(std::abs(two[0] - full[0]) / scaleE, std::abs(two[1] - full[1]) / scaleW_) / 15.0;
    const IsentropePoint next = at(t + dt, two[0], two[1]);
    const bool broken = !std::isfinite(err) || !std::isfinite(next.p);
    if (broken || err > kTolerance) {
      if (std::abs(dt) < 1e-12) break;  // cannot continue: treat as the end
      dt *= broken ? 0.25 : std::max(0.2, 0.9 * std::pow(kTolerance / err, 0.2));
      continue;
    }
    const double g = event(next);
    const bool end =
        next.c <= kVacuum * start_.c || t + dt < tEnd || (next.p <= 0.0 && t + dt < tTension);
    if (g >= 0.0) {
      // The zero lies within this step: Brent's method on the step fraction, each trial one
      // RK4 step from the last accepted point (shorter than the accepted step, so as accurate).
      auto within = [&](double s) {
        double z[2];
        rk4(t, y, s * dt, z);
        return event(at(t + s * dt, z[0], z[1]));
      };
      boost::uintmax_t iterations = 200;
      const auto [a, b] = boost::math::tools::toms748_solve(
          within, 0.0, 1.0, event(last), g, boost::math::tools::eps_tolerance<double>(52),
          iterations);
      const double s = 0.5 * (a + b);
      double z[2];
      rk4(t, y, s * dt, z);
      return {at(t + s * dt, z[0], z[1]), false};
    }
    if (end) return {next, true};
    t += dt;
    y[0] = two[0];
    y[1] = two[1];
    last = next;
    const double grow = err > 0.0 ? std::min(4.0, 0.9 * std::pow(kTolerance / err, 0.2)) : 4.0;
    dt = std::max(dt * grow, -10.0);
  }
  return {last, true};
}

Isentrope::Result Isentrope::expandToPressure(double p) const {
  return expandUntil([p](const IsentropePoint& q) { return p - q.p; });
}

}  // namespace pecm
