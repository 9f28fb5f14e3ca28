#pragma once
// Strength of a solid: its shear modulus G and its von Mises yield stress Y at a particle's
// state (docs/solids.md). A solid composes a strength model with its EOS (Spheral's EOS /
// strength split): the EOS gives the pressure, the strength model the deviatoric stress's
// elastic modulus and its bound, sqrt(3 J2) <= Y, that the radial return enforces
// (physics/solids/DeviatoricStress.hpp).
//
// Temperature, where a model reads it, is T = T0 + e / c_v (the model's own T0 and c_v):
// internal energy measured from the reference state at T0, all of it thermal (a first model; the
// cold compression energy of a strong shock counts as heat here, docs/solids.md).
#include <limits>
#include <string>

namespace pecm {

// What a strength model may read of a particle.
struct StrengthState {
  double plasticStrain = 0.0;  // equivalent plastic strain eps_p (>= 0)
  double strainRate = 0.0;     // equivalent plastic strain rate (1/s, >= 0)
  double rho = 0.0;            // density
  double e = 0.0;              // specific internal energy (J/kg)
  double p = 0.0;              // pressure (Pa)
};

class StrengthModel {
 public:
  virtual ~StrengthModel() = default;

  // Registered name, e.g. "johnson-cook".
  virtual std::string typeName() const = 0;
  // The name with all parameters (written to the output file).
  virtual std::string describe() const = 0;

  virtual double shearModulus(const StrengthState& s) const = 0;
  // The yield stress in the von Mises sense (uniaxial): the deviator is bounded by
  // sqrt(3/2 S:S) <= Y. Zero where the solid has melted.
  virtual double yieldStress(const StrengthState& s) const = 0;
  // The temperature the model takes at specific energy e (NaN for a model without one).
  virtual double temperature(double /*e*/) const {
    return std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace pecm
