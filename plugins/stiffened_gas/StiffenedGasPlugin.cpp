// Example out-of-tree material plugin: a stiffened-gas liquid (Harlow & Amsden 1971),
//   p = (gamma - 1) rho e - gamma p_inf,   c^2 = gamma (p + p_inf) / rho,
// e.g. water with gamma = 4.4, p_inf = 6.0e8 Pa. Built as a shared library and loaded from a
// scene's `plugins = ["pecm_stiffened_gas"]`.
//
// Usage:  eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/catalog/PluginApi.hpp"
#include "framework/scene/SceneNode.hpp"

namespace {

class StiffenedGasEos final : public pecm::Eos {
 public:
  StiffenedGasEos(double gamma, double pInf) : gamma_(gamma), pInf_(pInf) {}
  std::string typeName() const override { return "stiffened-gas"; }
  std::string describe() const override {
    std::ostringstream s;
    s.precision(17);
    s << "stiffened-gas gamma=" << gamma_ << " p_inf=" << pInf_;
    return s.str();
  }
  double pressure(double rho, double e) const override {
    return (gamma_ - 1.0) * rho * e - gamma_ * pInf_;
  }
  double soundSpeed(double rho, double e) const override {
    const double c2 = gamma_ * (pressure(rho, e) + pInf_) / rho;
    return c2 >= 0.0 ? std::sqrt(c2) : std::numeric_limits<double>::quiet_NaN();
  }
  Derivatives pressureDerivatives(double rho, double e) const override {
    return {(gamma_ - 1.0) * e, (gamma_ - 1.0) * rho};
  }
  double energyFromPressure(double rho, double p) const override {
    return (p + gamma_ * pInf_) / ((gamma_ - 1.0) * rho);
  }
  // c^2 = gamma (p + p_inf) / rho = gamma (gamma - 1)(e - p_inf/rho).
  double minimumEnergy(double rho) const override { return pInf_ / rho; }

 private:
  double gamma_, pInf_;
};

}  // namespace

PECM_PLUGIN_ENTRY {
  if (api->abiVersion != pecm::kPluginAbiVersion) return 1;
  api->catalog->addEos(
      "stiffened-gas", "p = (gamma - 1) rho e - gamma p_inf (plugin example: liquids)",
      [](const pecm::SceneNode& node, const pecm::BuildContext&) -> std::unique_ptr<pecm::Eos> {
        const double gamma = node.number("gamma");
        if (!(gamma > 1.0)) node.fail("gamma", "must be > 1 (got " + std::to_string(gamma) + ")");
        const double pInf = node.positive("p_inf", 0.0, /*allowZero=*/true);
        return std::make_unique<StiffenedGasEos>(gamma, pInf);
      });
  return 0;
}
