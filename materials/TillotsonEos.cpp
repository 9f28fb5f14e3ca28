#include "materials/TillotsonEos.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The root of a function f that is < 0 at lo and >= 0 at hi, by bisection to the resolution of
// doubles.
template <class F>
double bisect(double lo, double hi, F negative) {
  for (int i = 0; i < 400; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (negative(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

std::unique_ptr<Eos> TillotsonEos::fromScene(const SceneNode& node, const BuildContext& context) {
  Parameters p{};
  p.rho0 = node.positive("rho0", context.referenceDensity);
  if (!(p.rho0 > 0.0)) node.fail("rho0", "needs a reference density > 0");
  p.a = node.nonNegative("a");
  p.b = node.nonNegative("b");
  p.A = node.positive("A");
  p.B = node.nonNegative("B");
  p.E0 = node.positive("E0");
  p.Eiv = node.positive("E_iv");
  p.Ecv = node.positive("E_cv");
  p.alpha = node.nonNegative("alpha");
  p.beta = node.nonNegative("beta");
  if (!(p.Ecv > p.Eiv)) {
    node.fail("E_cv", "must exceed E_iv (got E_cv = " + std::to_string(p.Ecv) +
                          ", E_iv = " + std::to_string(p.Eiv) + ")");
  }
  return std::make_unique<TillotsonEos>(p);
}

TillotsonEos::State TillotsonEos::compressed(double rho, double e) const {
  const double eta = rho / q_.rho0, mu = eta - 1.0;
  const double w = 1.0 + e / (q_.E0 * eta * eta);
  // dw/de = 1 / (E0 eta^2), dw/drho = -2 (w - 1) / rho.
  return {(q_.a + q_.b / w) * rho * e + q_.A * mu + q_.B * mu * mu,
          (q_.a + q_.b / w) * e + 2.0 * q_.b * e * (w - 1.0) / (w * w) +
              (q_.A + 2.0 * q_.B * mu) / q_.rho0,
          rho * (q_.a + q_.b / (w * w))};
}

TillotsonEos::State TillotsonEos::expanded(double rho, double e) const {
  const double eta = rho / q_.rho0, mu = eta - 1.0, z = 1.0 / eta - 1.0;
  const double w = 1.0 + e / (q_.E0 * eta * eta);
  const double decay = std::exp(-q_.beta * z), x = std::exp(-q_.alpha * z * z);
  const double f = q_.b * rho * e / w, g = q_.A * mu * decay;
  // dz/drho = -rho0 / rho^2.
  const double dF = q_.b * e / w + 2.0 * q_.b * e * (w - 1.0) / (w * w);
  const double dG = q_.A * decay * (1.0 / q_.rho0 + mu * q_.beta * q_.rho0 / (rho * rho));
  const double dX = x * 2.0 * q_.alpha * z * q_.rho0 / (rho * rho);
  return {q_.a * rho * e + (f + g) * x, q_.a * e + x * (dF + dG) + (f + g) * dX,
          q_.a * rho + x * q_.b * rho / (w * w)};
}

TillotsonEos::State TillotsonEos::state(double rho, double e) const {
  // At and below the pole of w the form diverges: no admissible state.
  if (!(e > energyPole(rho))) return {-kInf, -kInf, kInf};
  if (rho >= q_.rho0 || e <= q_.Eiv) return compressed(rho, e);
  if (e >= q_.Ecv) return expanded(rho, e);
  const double span = q_.Ecv - q_.Eiv, l = (e - q_.Eiv) / span;
  const State c = compressed(rho, e), x = expanded(rho, e);
  return {l * x.p + (1.0 - l) * c.p, l * x.dRho + (1.0 - l) * c.dRho,
          l * x.dE + (1.0 - l) * c.dE + (x.p - c.p) / span};
}

double TillotsonEos::soundSpeed(double rho, double e) const {
  const State s = state(rho, e);
  const double c2 = s.dRho + s.p / (rho * rho) * s.dE;
  return c2 >= 0.0 && std::isfinite(c2) ? std::sqrt(c2) : std::numeric_limits<double>::quiet_NaN();
}

double TillotsonEos::energyFromPressure(double rho, double p) const {
  // p rises with e from -infinity at the pole.
  const double lo = energyPole(rho);
  double hi = std::max(std::abs(lo), 1.0);
  for (int i = 0; i < 200 && pressure(rho, hi) < p; ++i) hi *= 2.0;
  return bisect(lo, hi, [&](double e) { return pressure(rho, e) < p; });
}

double TillotsonEos::minimumEnergy(double rho) const {
  auto inadmissible = [&](double e) { return std::isnan(soundSpeed(rho, e)); };
  const double lo = energyPole(rho);
  double hi = std::max(std::abs(lo), 1.0);
  for (int i = 0; i < 200 && inadmissible(hi); ++i) hi *= 2.0;
  return bisect(lo, hi, inadmissible);
}

std::string TillotsonEos::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "tillotson rho0=" << q_.rho0 << " a=" << q_.a << " b=" << q_.b << " A=" << q_.A
    << " B=" << q_.B << " E0=" << q_.E0 << " E_iv=" << q_.Eiv << " E_cv=" << q_.Ecv
    << " alpha=" << q_.alpha << " beta=" << q_.beta;
  return s.str();
}

}  // namespace pecm
