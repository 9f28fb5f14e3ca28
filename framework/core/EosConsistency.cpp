// The EOS consistency checks of framework/core/EosConsistency.hpp: the sampling around a
// matter's initial states and the five checks over it.
#include "framework/core/EosConsistency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "framework/core/Eos.hpp"

namespace pecm {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The two terms of c^2 = dp/drho|_e + p/rho^2 dp/de|_rho by centred differences.
struct DifferencedTerms {
  double dRho;
  double pTerm;
};

DifferencedTerms differencedTerms(const Eos& eos, double rho, double e, double hRho, double hE) {
  const double dpdrho = (eos.pressure(rho + hRho, e) - eos.pressure(rho - hRho, e)) / (2 * hRho);
  const double dpde = (eos.pressure(rho, e + hE) - eos.pressure(rho, e - hE)) / (2 * hE);
  return {dpdrho, eos.pressure(rho, e) / (rho * rho) * dpde};
}

// num / den for den > 0; 0 / 0 is no error, x / 0 an infinite one (NaN stays NaN).
double relative(double num, double den) {
  if (den > 0.0) return num / den;
  return num == 0.0 ? 0.0 : (std::isnan(num) ? kNaN : kInf);
}

void record(EosCheck& check, double error, double rho, double e) {
  ++check.states;
  if (!(error <= check.tolerance)) ++check.failed;  // NaN fails
  if (std::isnan(check.maxError)) return;
  if (std::isnan(error) || error > check.maxError || check.states == 1) {
    check.maxError = error;
    check.worstRho = rho;
    check.worstE = e;
  }
}

EosCheck named(const char* name, double tolerance) {
  EosCheck c;
  c.name = name;
  c.tolerance = tolerance;
  return c;
}

}  // namespace

double differencedSoundSpeed2(const Eos& eos, double rho, double e, double hRho, double hE) {
  const DifferencedTerms t = differencedTerms(eos, rho, e, hRho, hE);
  return t.dRho + t.pTerm;
}

std::size_t EosSampling::states() const {
  std::size_t n = 0;
  for (const auto& row : energies) n += row.size();
  return n;
}

EosSampling sampleAround(const Eos& eos, std::span<const double> rho, std::span<const double> e) {
  const auto [lo, hi] = std::minmax_element(rho.begin(), rho.end());
  double scale = 0.0, eMean = 0.0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    const double eMin = eos.minimumEnergy(rho[i]);
    if (std::isfinite(eMin)) scale = std::max(scale, e[i] - eMin);
    eMean += e[i] / static_cast<double>(rho.size());
  }
  if (!(scale > 0.0)) {
    for (std::size_t i = 0; i < rho.size(); ++i) {
      const double c = eos.soundSpeed(rho[i], e[i]);
      if (std::isfinite(c)) scale = std::max(scale, c * c);
      scale = std::max(scale, std::abs(e[i]));
    }
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;

  EosSampling s;
  s.energyScale = scale;
  constexpr int kDensities = 9;
  const double rhoLo = 0.5 * *lo, rhoHi = 2.0 * *hi;
  constexpr double kAbove[] = {-0.1, -0.01, 1e-3, 1e-2, 0.1, 0.3, 1.0, 3.0, 10.0};
  constexpr double kAround[] = {-10.0, -3.0, -1.0, -0.3, 0.0, 0.3, 1.0, 3.0, 10.0};
  int bounded = 0;
  for (int k = 0; k < kDensities; ++k) {
    const double r = rhoLo * std::pow(rhoHi / rhoLo, k / (kDensities - 1.0));
    const double eMin = eos.minimumEnergy(r);
    std::vector<double> row;
    if (std::isfinite(eMin)) {
      for (double f : kAbove) row.push_back(eMin + scale * f);
      ++bounded;
    } else {
      for (double f : kAround) row.push_back(eMean + scale * f);
    }
    s.densities.push_back(r);
    s.energies.push_back(std::move(row));
  }
  char line[320];
  std::snprintf(line, sizeof line,
                "%d densities in [%.6g, %.6g] kg/m^3 (0.5 to 2 times the initial ones),\n"
                "at each e = %s + s f, f in [%s], s = %.6g J/kg",
                kDensities, rhoLo, rhoHi,
                bounded == kDensities ? "e_min(rho)"
                : bounded == 0        ? "mean initial e"
                                      : "e_min(rho) (or the mean initial e)",
                bounded == kDensities ? "-0.1, 10" : "-10, 10", scale);
  s.description = line;
  return s;
}

bool EosConsistencyReport::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const EosCheck& c) { return c.passed(); });
}

std::string EosConsistencyReport::failedChecks() const {
  std::string out;
  for (const auto& c : checks) {
    if (!c.passed()) out += (out.empty() ? "" : ", ") + c.name;
  }
  return out;
}

EosConsistencyReport checkEosConsistency(const Eos& eos, const EosSampling& sampling,
                                         const EosTolerances& tol) {
  EosCheck derivatives = named("c2-derivatives", tol.soundSpeed);
  EosCheck difference = named("c2-difference", tol.soundSpeed);
  EosCheck inverse = named("inverse", tol.inverse);
  EosCheck nan = named("nan", tol.soundSpeed);
  EosCheck minimum = named("minimum-energy", tol.minimumEnergy);
  const double s = sampling.energyScale;
  for (std::size_t k = 0; k < sampling.densities.size(); ++k) {
    const double rho = sampling.densities[k];
    const double eMin = eos.minimumEnergy(rho);
    for (const double e : sampling.energies[k]) {
      const double c = eos.soundSpeed(rho, e);
      const double p = eos.pressure(rho, e);
      const Eos::Derivatives d = eos.pressureDerivatives(rho, e);
      const double pTerm = p / (rho * rho) * d.dE;
      const double c2 = d.dRho + pTerm;
      const double terms = std::max({std::abs(c2), std::abs(d.dRho), std::abs(pTerm)});
      // Within the tolerance of c^2 = 0 a state may go either way.
      const bool decided = !(std::abs(c2) <= tol.soundSpeed * terms);
      const bool mismatch = decided && std::isnan(c) != (c2 < 0.0);
      record(nan, mismatch ? relative(std::abs(c2), terms) : 0.0, rho, e);
      if (std::isnan(c) || e < eMin) continue;
      const double cc = c * c;
      record(derivatives, relative(std::abs(cc - c2), std::max(terms, cc)), rho, e);
      const DifferencedTerms t =
          differencedTerms(eos, rho, e, 1e-6 * rho, 1e-6 * std::max(std::abs(e), s));
      const double fc2 = t.dRho + t.pTerm;
      const double fTerms = std::max({std::abs(fc2), std::abs(t.dRho), std::abs(t.pTerm), cc});
      record(difference, relative(std::abs(cc - fc2), fTerms), rho, e);
      if (d.dE != 0.0) {
        record(inverse,
               relative(std::abs(eos.energyFromPressure(rho, p) - e), std::max(std::abs(e), s)),
               rho, e);
      }
    }
    if (eMin == -kInf) {
      for (const double e : sampling.energies[k]) {
        record(minimum, std::isnan(eos.soundSpeed(rho, e)) ? 1.0 : 0.0, rho, e);
      }
    } else if (!std::isfinite(eMin)) {
      record(minimum, kNaN, rho, eMin);
    } else {
      // Where soundSpeed turns NaN, within e_min +- s: NaN below, real above.
      double lo = eMin - s, hi = eMin + s;
      double error = 1.0;
      if (std::isnan(eos.soundSpeed(rho, lo)) && !std::isnan(eos.soundSpeed(rho, hi))) {
        for (int i = 0; i < 80 && hi - lo > 0.0; ++i) {
          const double mid = 0.5 * (lo + hi);
          if (mid <= lo || mid >= hi) break;
          (std::isnan(eos.soundSpeed(rho, mid)) ? lo : hi) = mid;
        }
        error = std::abs(0.5 * (lo + hi) - eMin) / s;
      }
      record(minimum, error, rho, eMin);
    }
  }
  EosConsistencyReport report;
  report.checks = {derivatives, difference, inverse, nan, minimum};
  return report;
}

}  // namespace pecm
