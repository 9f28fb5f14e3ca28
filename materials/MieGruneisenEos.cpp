#include "materials/MieGruneisenEos.hpp"

#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

std::unique_ptr<Eos> MieGruneisenEos::fromScene(const SceneNode& node,
                                                const BuildContext& context) {
  const double c0 = node.positive("c0");
  // s = 0: Us = c0; Gamma0 = 0: no thermal pressure.
  const double s = node.nonNegative("s");
  const double gamma0 = node.nonNegative("gamma0");
  const double rho0 = node.positive("rho0", context.referenceDensity);
  if (!(rho0 > 0.0)) node.fail("rho0", "needs a reference density > 0");
  return std::make_unique<MieGruneisenEos>(rho0, c0, s, gamma0);
}

std::string MieGruneisenEos::describe() const {
  std::ostringstream out;
  out.precision(17);
  out << "mie-gruneisen rho0=" << rho0_ << " c0=" << c0_ << " s=" << s_ << " gamma0=" << gamma0_
      << " expansion=linear";
  return out.str();
}

}  // namespace pecm
