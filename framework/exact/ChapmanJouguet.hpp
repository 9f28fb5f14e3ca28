#pragma once
// The Chapman-Jouguet state of a detonation: the point of the products' Hugoniot from the
// unreacted state (rho0, p0, e0, the detonation energy in e0) where the Rayleigh line
//   p - p0 = rho0^2 D^2 (v0 - v)       (v = 1 / rho)
// touches it, i.e. where D^2(v) = (p_H(v) - p0) / (rho0^2 (v0 - v)) is smallest. The Hugoniot
//   e = e0 + (p + p0)(v0 - v) / 2,  p = P(rho, e)
// is solved at each v by secant steps on p (one step is exact for a Mie-Grueneisen EOS, p linear
// in e), and D^2 is minimised by golden-section search. At the CJ point the flow behind the
// front is sonic, D = u + c (a check the tests make with the EOS's own sound speed).
// A detonation driven faster than D_CJ with nothing behind it to support it (a program burn at a
// prescribed D > D_CJ) is weak: its state is where the Rayleigh line of that D cuts the Hugoniot
// on the side of less compression, rho < rho_CJ, and the flow behind is supersonic, u + c < D.
#include "framework/core/Eos.hpp"

namespace pecm {

struct DetonationState {
  double detonationSpeed = 0.0;  // D, m/s
  double pressure = 0.0;         // p behind the front, Pa
  double density = 0.0;          // rho behind the front
  double energy = 0.0;           // e_CJ, J/kg
  double velocity = 0.0;         // particle velocity behind the front, u = D (1 - rho0 / rho)
};

// The products' Hugoniot pressure at density rho from the unreacted state.
double hugoniotPressure(const Eos& products, double rho0, double p0, double e0, double rho);

DetonationState chapmanJouguet(const Eos& products, double rho0, double p0, double e0);

// The weak detonation at speed D >= D_CJ (the CJ state at D = D_CJ). Throws std::domain_error
// below D_CJ: no steady detonation runs slower.
DetonationState weakDetonation(const Eos& products, double rho0, double p0, double e0, double D);

}  // namespace pecm
