#include "framework/exact/Hugoniot.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <stdexcept>

namespace pecm {

ShockState shockState(const Eos& eos, double rhoK, double eK, double pK, double p) {
  const double tauK = 1.0 / rhoK;
  auto residual = [&](double tau) {
    return eos.pressure(1.0 / tau, eK + 0.5 * (p + pK) * (tauK - tau)) - p;
  };
  ShockState s;
  if (!(p > pK)) {
    s.rho = rhoK;
    s.e = eK;
    return s;
  }
  double hi = tauK;
  double fHi = pK - p;  // residual(tauK) < 0
  double lo = tauK;
  double fLo = fHi;
  for (int k = 0; k < 400 && !(fLo > 0.0); ++k) {
    hi = lo;
    fHi = fLo;
    lo = tauK * std::pow(0.9, k + 1);
    fLo = residual(lo);
  }
  if (!(fLo > 0.0)) {
    throw std::domain_error("Hugoniot: no compressed state reaches the shock pressure");
  }
  boost::uintmax_t iterations = 300;
  const auto [a, b] = boost::math::tools::toms748_solve(
      residual, lo, hi, fLo, fHi, boost::math::tools::eps_tolerance<double>(52), iterations);
  const double tau = 0.5 * (a + b);
  s.rho = 1.0 / tau;
  s.e = eK + 0.5 * (p + pK) * (tauK - tau);
  s.massFlux = std::sqrt((p - pK) / (tauK - tau));
  s.jump = std::sqrt((p - pK) * (tauK - tau));
  return s;
}

}  // namespace pecm
