#include "materials/JohnsonCookStrength.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

std::unique_ptr<StrengthModel> JohnsonCookStrength::fromScene(const SceneNode& node,
                                                              const BuildContext&) {
  Parameters p{};
  p.G = node.positive("G");
  p.A = node.nonNegative("A");
  p.B = node.nonNegative("B");
  p.n = node.positive("n");
  p.C = node.nonNegative("C");
  p.m = node.positive("m");
  p.cv = node.positive("cv");
  p.tRoom = node.positive("t_room", 298.0);
  p.tMelt = node.positive("t_melt");
  p.epsDot0 = node.positive("eps_dot0", 1.0);
  if (!(p.tMelt > p.tRoom)) {
    node.fail("t_melt", "must exceed t_room (got t_melt = " + std::to_string(p.tMelt) +
                            " K, t_room = " + std::to_string(p.tRoom) + " K)");
  }
  return std::make_unique<JohnsonCookStrength>(p);
}

double JohnsonCookStrength::yieldStress(const StrengthState& s) const {
  const double tStar = (temperature(s.e) - q_.tRoom) / (q_.tMelt - q_.tRoom);
  if (tStar >= 1.0) return 0.0;
  const double thermal = tStar > 0.0 ? 1.0 - std::pow(tStar, q_.m) : 1.0;
  const double hardening = q_.A + q_.B * std::pow(std::max(s.plasticStrain, 0.0), q_.n);
  const double rate = 1.0 + q_.C * std::log(std::max(s.strainRate / q_.epsDot0, 1.0));
  return hardening * rate * thermal;
}

std::string JohnsonCookStrength::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "johnson-cook G=" << q_.G << " A=" << q_.A << " B=" << q_.B << " n=" << q_.n << " C=" << q_.C
    << " m=" << q_.m << " t_melt=" << q_.tMelt << " t_room=" << q_.tRoom << " cv=" << q_.cv
    << " eps_dot0=" << q_.epsDot0;
  return s.str();
}

}  // namespace pecm
