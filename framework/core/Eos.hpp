#pragma once
// Equation of state interface: p(rho, e) and c(rho, e). Materials compose an Eos; they do not
// inherit from it (Spheral's EOS/strength split).
#include <cstddef>
#include <span>
#include <string>

namespace pecm {

class Eos {
 public:
  virtual ~Eos() = default;

  // Registered name, e.g. "ideal-gas".
  virtual std::string typeName() const = 0;
  // Human-readable description with all parameters (written to the output file).
  virtual std::string describe() const = 0;

  virtual double pressure(double rho, double e) const = 0;
  virtual double soundSpeed(double rho, double e) const = 0;
  // Specific internal energy for a given density and pressure (used to set initial states).
  virtual double energyFromPressure(double rho, double p) const = 0;

  // Batched evaluation over a range of particles: one virtual call per matter and stage.
  virtual void evaluate(std::span<const double> rho, std::span<const double> e, std::span<double> p,
                        std::span<double> c) const {
    for (std::size_t i = 0; i < rho.size(); ++i) {
      p[i] = pressure(rho[i], e[i]);
      c[i] = soundSpeed(rho[i], e[i]);
    }
  }
};

}  // namespace pecm
