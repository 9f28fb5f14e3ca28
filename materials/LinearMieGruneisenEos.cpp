#include "materials/LinearMieGruneisenEos.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/scene/SceneNode.hpp"
#include "materials/IdealGasEos.hpp"

namespace pecm {

std::unique_ptr<Eos> LinearMieGruneisenEos::fromScene(const SceneNode& node,
                                                      const BuildContext& context) {
  const double c0 = node.positive("c0", 0.0, /*allowZero=*/true);
  // gamma = 1 (Grueneisen Gamma = 0) is a solid without thermal pressure: p = c0^2 (rho - rho0)
  // whatever its energy (the conduction references use it: heat without motion).
  const double gamma = node.number("gamma");
  if (!(gamma >= 1.0)) node.fail("gamma", "must be >= 1 (got " + std::to_string(gamma) + ")");
  const double rho0 = node.positive("rho0", context.referenceDensity);
  if (!(rho0 > 0.0)) node.fail("rho0", "needs a reference density > 0");
  const std::string option = node.choice("sound_speed", "consistent", {"consistent", "gamma-law"});
  if (gamma == 1.0 && option == "gamma-law") {
    node.fail("gamma", "must be > 1 with sound_speed = \"gamma-law\" (c^2 = gamma (gamma - 1) e)");
  }
  return std::make_unique<LinearMieGruneisenEos>(
      c0, gamma, rho0, option == "consistent" ? SoundSpeed::Consistent : SoundSpeed::GammaLaw);
}

double LinearMieGruneisenEos::soundSpeed(double rho, double e) const {
  const double c2 = option_ == SoundSpeed::Consistent
                        ? c0_ * c0_ + (gamma_ - 1.0) * (e + pressure(rho, e) / rho)
                        : gamma_ * (gamma_ - 1.0) * e;
  return c2 >= 0.0 ? std::sqrt(c2) : std::numeric_limits<double>::quiet_NaN();
}

std::string LinearMieGruneisenEos::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "linear-mie-gruneisen c0=" << c0_ << " gamma=" << gamma_ << " rho0=" << rho0_
    << " sound_speed=" << (option_ == SoundSpeed::Consistent ? "consistent" : "gamma-law");
  return s.str();
}

}  // namespace pecm
