#include "materials/Fluid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

Fluid::Fluid(const SceneNode& node, const BuildContext& context)
    : SubstantialMatter(node, context) {
  cavitate_ = node.choice("negative_pressure", "allow", {"allow", "cavitate"}) == "cavitate";
  pCavitation_ = node.number("p_cavitation", 0.0);
  if (!cavitate_ && node.has("p_cavitation")) {
    node.fail("p_cavitation", "is used only with negative_pressure = \"cavitate\"");
  }
}

std::string Fluid::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << SubstantialMatter::describe() << "; negative_pressure="
    << (cavitate_ ? "cavitate p_cavitation=" + std::to_string(pCavitation_) : "allow");
  return s.str();
}

void Fluid::updateState(std::span<const double> rho, std::span<const double> e, std::span<double> p,
                        std::span<double> c) const {
  SubstantialMatter::updateState(rho, e, p, c);
  if (!cavitate_) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] < pCavitation_) {
      p[i] = pCavitation_;
      if (!std::isfinite(c[i])) c[i] = 0.0;
    }
  }
}

}  // namespace pecm
