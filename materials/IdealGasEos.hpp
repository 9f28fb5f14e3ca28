#pragma once
// Ideal gamma-law gas: p = (gamma - 1) rho e, c = sqrt(gamma (gamma - 1) e) (the paper's Table 2,
// examples 1-3).
//
// Usage:  eos = { type = "ideal-gas", gamma = 1.4 }      # gamma > 1
#include <algorithm>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

class IdealGasEos final : public Eos {
 public:
  explicit IdealGasEos(double gamma) : gamma_(gamma) {}
  static std::unique_ptr<Eos> fromScene(const SceneNode& node, const BuildContext& context);

  std::string typeName() const override { return "ideal-gas"; }
  std::string describe() const override;
  double pressure(double rho, double e) const override { return (gamma_ - 1.0) * rho * e; }
  double soundSpeed(double, double e) const override {
    return std::sqrt(gamma_ * (gamma_ - 1.0) * e);
  }
  Derivatives pressureDerivatives(double rho, double e) const override {
    return {(gamma_ - 1.0) * e, (gamma_ - 1.0) * rho};
  }
  double energyFromPressure(double rho, double p) const override {
    return p / ((gamma_ - 1.0) * rho);
  }
  double minimumEnergy(double) const override { return 0.0; }
  void minimumEnergies(std::span<const double>, std::span<double> eMin) const override {
    std::fill(eMin.begin(), eMin.end(), 0.0);
  }
  double gammaLawIndex() const override { return gamma_; }
  void evaluate(std::span<const double> rho, std::span<const double> e, std::span<double> p,
                std::span<double> c) const override;
  double gamma() const { return gamma_; }

 private:
  double gamma_;
};

// Reads a gamma > 1 from an EOS table.
double readGamma(const SceneNode& node);

}  // namespace pecm
