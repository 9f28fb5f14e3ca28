#include "framework/exact/ChapmanJouguet.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pecm {

double hugoniotPressure(const Eos& products, double rho0, double p0, double e0, double rho) {
  const double dv = 1.0 / rho0 - 1.0 / rho;
  auto residual = [&](double p) { return products.pressure(rho, e0 + 0.5 * (p + p0) * dv) - p; };
  double a = p0, b = p0 + 1.0e9;
  double fa = residual(a), fb = residual(b);
  for (int k = 0; k < 50 && fb != 0.0; ++k) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = residual(b);
    if (std::abs(b - a) <= 1e-14 * std::abs(b)) break;
  }
  return b;
}

namespace {

// D^2 of the Rayleigh line from the unreacted state through the Hugoniot's point at rho.
double rayleighSpeed2(const Eos& products, double rho0, double p0, double e0, double rho) {
  const double dv = 1.0 / rho0 - 1.0 / rho;
  return (hugoniotPressure(products, rho0, p0, e0, rho) - p0) / (rho0 * rho0 * dv);
}

DetonationState stateAt(const Eos& products, double rho0, double p0, double e0, double rho) {
  DetonationState s;
  s.density = rho;
  s.detonationSpeed = std::sqrt(rayleighSpeed2(products, rho0, p0, e0, rho));
  s.pressure = hugoniotPressure(products, rho0, p0, e0, rho);
  s.energy = e0 + 0.5 * (s.pressure + p0) * (1.0 / rho0 - 1.0 / rho);
  s.velocity = s.detonationSpeed * (1.0 - rho0 / rho);
  return s;
}

}  // namespace

DetonationState chapmanJouguet(const Eos& products, double rho0, double p0, double e0) {
  auto speed2 = [&](double rho) { return rayleighSpeed2(products, rho0, p0, e0, rho); };
  // Golden section in rho over (1.001, 4) rho0, where a detonation's CJ density lies.
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 1.001 * rho0, hi = 4.0 * rho0;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = speed2(x1), f2 = speed2(x2);
  for (int k = 0; k < 200 && hi - lo > 1e-12 * rho0; ++k) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = speed2(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = speed2(x2);
    }
  }
  const DetonationState s = stateAt(products, rho0, p0, e0, 0.5 * (lo + hi));
  if (!(s.detonationSpeed > 0.0) || !std::isfinite(s.pressure)) {
    throw std::runtime_error("no Chapman-Jouguet state on the products' Hugoniot");
  }
  return s;
}

DetonationState weakDetonation(const Eos& products, double rho0, double p0, double e0, double D) {
  const DetonationState cj = chapmanJouguet(products, rho0, p0, e0);
  if (D < cj.detonationSpeed * (1.0 - 1e-12)) {
    throw std::domain_error("no steady detonation at D = " + std::to_string(D) +
                            " m/s, below D_CJ = " + std::to_string(cj.detonationSpeed) + " m/s");
  }
  // On (rho0, rho_CJ] D^2(rho) falls from +infinity (the energy released at rho0) to D_CJ^2:
  // bisection for D^2(rho) = D^2.
  double lo = rho0 * (1.0 + 1e-9), hi = cj.density;
  for (int k = 0; k < 200 && hi - lo > 1e-13 * rho0; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rayleighSpeed2(products, rho0, p0, e0, mid) > D * D ? lo : hi) = mid;
  }
  return D <= cj.detonationSpeed ? cj : stateAt(products, rho0, p0, e0, 0.5 * (lo + hi));
}

}  // namespace pecm
