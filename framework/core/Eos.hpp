#pragma once
// Equation of state interface: p(rho, e) and c(rho, e). Materials compose an Eos; they do not
// inherit from it (Spheral's EOS/strength split).
//
// soundSpeed() is what the numerics use (an EOS may offer a non-consistent formula as an
// option, Table 2 of the paper); consistentSoundSpeed2() is always the thermodynamic one,
//   c^2 = dp/drho|_e + p / rho^2 dp/de|_rho,
// from pressureDerivatives(), which EOS override with exact forms (the default is a central
// difference). Exact solutions use the consistent one only.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

  struct Derivatives {
    double dRho;  // dp/drho at constant e
    double dE;    // dp/de at constant rho
  };
  virtual Derivatives pressureDerivatives(double rho, double e) const {
    const double hr = 1e-6 * rho;
    const double he = 1e-6 * std::max(std::abs(e), 1.0);
    return {(pressure(rho + hr, e) - pressure(rho - hr, e)) / (2.0 * hr),
            (pressure(rho, e + he) - pressure(rho, e - he)) / (2.0 * he)};
  }
  double consistentSoundSpeed2(double rho, double e) const {
    const Derivatives d = pressureDerivatives(rho, e);
    return d.dRho + pressure(rho, e) / (rho * rho) * d.dE;
  }

  // The adiabatic index of a gamma-law gas, p = (gamma - 1) rho e exactly, whose isentropes
  // the exact solutions then take in closed form (framework/exact/Isentrope.hpp); 0 for any
  // other EOS.
  virtual double gammaLawIndex() const { return 0.0; }

  // The density the EOS is parameterized about (a solid's or a liquid's rho0, the unreacted
  // explosive's rho0 of JWL), or NaN if it has none: an initial density more than a factor of 2
  // from it is flagged before a run (framework/run/Plausibility.hpp).
  virtual double referenceDensity() const { return std::numeric_limits<double>::quiet_NaN(); }

  // Lowest specific energy at density rho at which the state is admissible for the numerics
  // (a real sound speed, by the formula soundSpeed() uses); -infinity if there is none. The
  // positivity step limit (Simulation::stableStep) keeps every step's energy decrease within a
  // fraction of e - minimumEnergy(rho).
  virtual double minimumEnergy(double /*rho*/) const {
    return -std::numeric_limits<double>::infinity();
  }
  // minimumEnergy at each density of a block (one virtual call per block, as evaluate).
  virtual void minimumEnergies(std::span<const double> rho, std::span<double> eMin) const {
    for (std::size_t i = 0; i < rho.size(); ++i) eMin[i] = minimumEnergy(rho[i]);
  }

  // Batched evaluation over a range of particles: one virtual call per block of a matter's
  // particles and stage, from several threads at once on disjoint blocks (no shared writes).
  virtual void evaluate(std::span<const double> rho, std::span<const double> e, std::span<double> p,
                        std::span<double> c) const {
    for (std::size_t i = 0; i < rho.size(); ++i) {
      p[i] = pressure(rho[i], e[i]);
      c[i] = soundSpeed(rho[i], e[i]);
    }
  }
};

// The round-off band below an EOS's energy bound (docs/stability.md, "cold gas"): an energy
// e in [eMin - band, eMin) is taken as at the bound, where its EOS is evaluated, so that a
// cold particle (e = eMin) whose rate is round-off (de/dt = -1e-70 W/kg where every term of
// the sum is zero) neither sets the positivity step to 0 nor stops the run. The band is
// kEnergyRoundOff of the particle's energy scale, |e| + |eMin| + v^2 / 2: physically nothing,
// and far above what round-off makes of a sum of zeros.
inline constexpr double kEnergyRoundOff = 1e-12;
inline double energyRoundOffBand(double e, double eMin, double v2) {
  return kEnergyRoundOff * (std::abs(e) + std::abs(eMin) + 0.5 * v2);
}

// The positivity limit of a particle whose energy falls (de < 0) at Courant number 1: half its
// distance to the bound (at least the round-off band) over its rate (docs/decisions.md).
inline double energyPositivityStep(double e, double eMin, double v2, double de) {
  const double margin = std::max(e - eMin, energyRoundOffBand(e, eMin, v2));
  return 0.5 * margin / -de;
}

}  // namespace pecm
