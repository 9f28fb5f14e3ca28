// The JWL products' EOS (materials/JwlEos.hpp) and the Chapman-Jouguet state computed from its
// Hugoniot and the Rayleigh line (framework/exact/ChapmanJouguet.hpp), for TNT with the
// parameters of Dobratz & Crawford (LLNL Explosives Handbook, UCRL-52997, 1985): rho0 = 1630
// kg/m^3, A = 371.2 GPa, B = 3.231 GPa, R1 = 4.15, R2 = 0.95, omega = 0.30, E0 = 7.0 GPa
// (e0 = E0 / rho0), against the handbook's D = 6930 m/s and p_CJ = 21.0 GPa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "framework/exact/ChapmanJouguet.hpp"
#include "materials/JwlEos.hpp"

using namespace pecm;

namespace {

const JwlEos kTnt({3.712e11, 3.231e9, 4.15, 0.95, 0.30, 1630.0});
constexpr double kRho0 = 1630.0, kE0 = 7.0e9 / 1630.0;

}  // namespace

TEST(Jwl, DerivativesAndSoundSpeedAreConsistent) {
  for (double rho : {800.0, 1630.0, 2200.0}) {
    for (double e : {1.0e6, 4.0e6, 8.0e6}) {
      const auto exact = kTnt.pressureDerivatives(rho, e);
      const double hr = 1e-6 * rho, he = 1e-6 * e;
      const double dRho = (kTnt.pressure(rho + hr, e) - kTnt.pressure(rho - hr, e)) / (2 * hr);
      const double dE = (kTnt.pressure(rho, e + he) - kTnt.pressure(rho, e - he)) / (2 * he);
      EXPECT_NEAR(exact.dRho / dRho, 1.0, 1e-7) << rho << " " << e;
      EXPECT_NEAR(exact.dE / dE, 1.0, 1e-7) << rho << " " << e;
      EXPECT_NEAR(kTnt.energyFromPressure(rho, kTnt.pressure(rho, e)), e, 1e-9 * e);
    }
    // At the minimum energy c^2 = 0.
    const double eMin = kTnt.minimumEnergy(rho);
    EXPECT_NEAR(kTnt.consistentSoundSpeed2(rho, eMin), 0.0, 1e-6 * kTnt.parameters().A / rho);
  }
}

TEST(Jwl, ChapmanJouguetStateOfTntMatchesTheHandbook) {
  const DetonationState cj = chapmanJouguet(kTnt, kRho0, 0.0, kE0);
  std::printf(
      "TNT CJ: D = %.1f m/s (handbook 6930), p = %.3f GPa (21.0), rho = %.1f kg/m^3, "
      "u = %.1f m/s\n",
      cj.detonationSpeed, cj.pressure * 1e-9, cj.density, cj.velocity);
  // Measured: 6929.4 m/s and 21.000 GPa (rho_CJ = 2227.7 kg/m^3, u = 1859.2 m/s).
  EXPECT_NEAR(cj.detonationSpeed / 6930.0, 1.0, 1e-3);
  EXPECT_NEAR(cj.pressure / 21.0e9, 1.0, 5e-3);
  // On the Hugoniot and the Rayleigh line, and sonic behind the front: D = u + c.
  const double v0 = 1.0 / kRho0, v = 1.0 / cj.density;
  EXPECT_NEAR(kTnt.pressure(cj.density, cj.energy) / cj.pressure, 1.0, 1e-12);
  EXPECT_NEAR(cj.energy, kE0 + 0.5 * cj.pressure * (v0 - v), 1e-9 * cj.energy);
  EXPECT_NEAR(cj.pressure, kRho0 * kRho0 * cj.detonationSpeed * cj.detonationSpeed * (v0 - v),
              1e-9 * cj.pressure);
  const double c = kTnt.soundSpeed(cj.density, cj.energy);
  EXPECT_NEAR((cj.velocity + c) / cj.detonationSpeed, 1.0, 1e-5);
}
