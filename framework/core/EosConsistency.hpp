#pragma once
// Thermodynamic consistency of an equation of state, checked on a grid of states (pecm
// check-eos, tests/test_eos.cpp, tests/test_check_eos.cpp). The checks, each with the relative
// error it measures:
//   c2-derivatives  soundSpeed^2 against dp/drho|_e + p/rho^2 dp/de|_rho from the EOS's own
//                   pressureDerivatives(), relative to the largest of |c^2| and the two terms;
//   c2-difference   the same with centred differences of pressure() (steps 1e-6 rho and
//                   1e-6 max(|e|, s), s the energy scale of the sampling);
//   inverse         |energyFromPressure(rho, pressure(rho, e)) - e| / max(|e|, s), where
//                   dp/de != 0 (p independent of e cannot be inverted);
//   nan             soundSpeed is NaN exactly where the c^2 of pressureDerivatives() is < 0: at a
//                   mismatch the error is |c^2| relative to its terms (states within the
//                   tolerance of c^2 = 0 count as either);
//   minimum-energy  at each density, where soundSpeed turns NaN (found by bisection within
//                   e_min +- s) lies at minimumEnergy(rho): the distance relative to s; 1 when it
//                   does not turn NaN there. With minimumEnergy = -infinity, soundSpeed must be
//                   real at every sampled state (error 1 at each NaN).
// c2-derivatives, c2-difference and inverse use the admissible states (soundSpeed real, e at or
// above minimumEnergy); nan uses all of them.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace pecm {

class Eos;

// c^2 = dp/drho|_e + p/rho^2 dp/de|_rho from centred differences of pressure(), steps hRho, hE.
double differencedSoundSpeed2(const Eos& eos, double rho, double e, double hRho, double hE);

// The states an EOS is checked at: each density with its own energies.
struct EosSampling {
  std::vector<double> densities;
  std::vector<std::vector<double>> energies;  // energies[k]: the energies at densities[k]
  double energyScale = 1.0;                   // s, J/kg
  // How the states were chosen (two lines, for the report).
  std::string description;
  std::size_t states() const;
};

// Around a matter's initial states (rho[i], e[i]): 9 densities spaced geometrically over
// [0.5 min rho, 2 max rho]; the energy scale s the largest e[i] - minimumEnergy(rho[i]) (else
// the largest of c^2 and |e[i]|, else 1 J/kg); at each density the energies
// minimumEnergy(rho) + s f, f in {-0.1, -0.01, 1e-3, 1e-2, 0.1, 0.3, 1, 3, 10} (with
// minimumEnergy = -infinity: the mean initial e + s f, f in {-10, -3, -1, -0.3, 0, 0.3, 1, 3,
// 10}). rho and e must be non-empty and of one size.
EosSampling sampleAround(const Eos& eos, std::span<const double> rho, std::span<const double> e);

struct EosTolerances {
  double soundSpeed = 1e-6;     // c2-derivatives, c2-difference, nan
  double inverse = 1e-9;        // inverse
  double minimumEnergy = 1e-6;  // minimum-energy
};

// One check over the sampled states.
struct EosCheck {
  std::string name;        // "c2-derivatives", ...
  std::size_t states = 0;  // states (densities for minimum-energy) it was evaluated at
  std::size_t failed = 0;  // of which beyond the tolerance (or not finite)
  double maxError = 0.0;   // the largest relative error (NaN when one was not finite)
  double tolerance = 0.0;
  double worstRho = 0.0;  // where the largest error is
  double worstE = 0.0;
  bool passed() const { return failed == 0; }
};

struct EosConsistencyReport {
  std::vector<EosCheck> checks;  // in the order of the header's list
  bool passed() const;
  // The names of the checks that failed, comma-separated; empty when all passed.
  std::string failedChecks() const;
};

EosConsistencyReport checkEosConsistency(const Eos& eos, const EosSampling& sampling,
                                         const EosTolerances& tolerances = {});

}  // namespace pecm
