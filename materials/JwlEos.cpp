#include "materials/JwlEos.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

std::unique_ptr<Eos> JwlEos::fromScene(const SceneNode& node, const BuildContext& context) {
  Parameters p{};
  p.A = node.positive("A");
  p.B = node.positive("B", 0.0, /*allowZero=*/true);
  p.R1 = node.positive("R1");
  p.R2 = node.positive("R2");
  p.omega = node.positive("omega");
  p.rho0 = node.positive("rho0", context.referenceDensity);
  if (!(p.R1 > p.R2)) {
    node.fail("R1", "must exceed R2 (got R1 = " + std::to_string(p.R1) +
                        ", R2 = " + std::to_string(p.R2) + ")");
  }
  return std::make_unique<JwlEos>(p);
}

double JwlEos::referencePressure(double rho) const {
  const double v = q_.rho0 / rho;
  return q_.A * (1.0 - q_.omega / (q_.R1 * v)) * std::exp(-q_.R1 * v) +
         q_.B * (1.0 - q_.omega / (q_.R2 * v)) * std::exp(-q_.R2 * v);
}

double JwlEos::referencePressureSlope(double rho) const {
  // d/dV [X (1 - w / (R V)) exp(-R V)] = X exp(-R V) (w / (R V^2) + w / V - R).
  const double v = q_.rho0 / rho;
  auto term = [&](double x, double r) {
    return x * std::exp(-r * v) * (q_.omega / (r * v * v) + q_.omega / v - r);
  };
  return term(q_.A, q_.R1) + term(q_.B, q_.R2);
}

double JwlEos::soundSpeed(double rho, double e) const {
  const double c2 = consistentSoundSpeed2(rho, e);
  return c2 >= 0.0 ? std::sqrt(c2) : std::numeric_limits<double>::quiet_NaN();
}

double JwlEos::minimumEnergy(double rho) const {
  const double g = -referencePressureSlope(rho) * (q_.rho0 / rho) / rho;
  return -(g + q_.omega * referencePressure(rho) / rho) / (q_.omega * (1.0 + q_.omega));
}

std::string JwlEos::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "jwl A=" << q_.A << " B=" << q_.B << " R1=" << q_.R1 << " R2=" << q_.R2
    << " omega=" << q_.omega << " rho0=" << q_.rho0;
  return s.str();
}

}  // namespace pecm
