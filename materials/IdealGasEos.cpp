#include "materials/IdealGasEos.hpp"

#include <cmath>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

double readGamma(const SceneNode& node) {
  const double g = node.number("gamma");
  if (!(g > 1.0)) node.fail("gamma", "must be > 1 (got " + std::to_string(g) + ")");
  return g;
}

std::unique_ptr<Eos> IdealGasEos::fromScene(const SceneNode& node, const BuildContext&) {
  return std::make_unique<IdealGasEos>(readGamma(node));
}

std::string IdealGasEos::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "ideal-gas gamma=" << gamma_;
  return s.str();
}

void IdealGasEos::evaluate(std::span<const double> rho, std::span<const double> e,
                           std::span<double> p, std::span<double> c) const {
  const double gm1 = gamma_ - 1.0;
  const double ggm1 = gamma_ * gm1;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    p[i] = gm1 * rho[i] * e[i];
    c[i] = std::sqrt(ggm1 * e[i]);
  }
}

}  // namespace pecm
