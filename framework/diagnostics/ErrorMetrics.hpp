#pragma once
// Error metrics of a run against its exact solution (docs/metrics.md), on one snapshot:
//   L1_q  = sum_i V_i |q_i - q_exact(x_i, t)| / sum_i V_i,  V_i = m_i / rho_i, for q in rho, u,
//           p, e over the particles whose position lies in the scene's initial domain;
//   L1n_q = L1_q / (max - min of the exact q over the domain);
//   mean_rho = sum_i |rho_i - rho_exact(x_i, t)| / N over the same particles (unweighted: the
//           measure of the equal-mass Sod benchmarks, docs/benchmarks.md);
//   gap   = (x_first_right - x_last_left) / ((V_last_left^(1/D) + V_first_right^(1/D)) / 2) at
//           the material interface (1: a continuous interface; > 1 separation; < 1
//           interpenetration; in 2D/3D the extreme particles along x of a planar problem);
//   overheat = max_i (e_i - e_exact(x_i, t)) / e0 over the particles that started within 10
//           initial spacings of the interface, e0 their matter's initial e (double
//           rarefactions only).
// Positions are the first coordinate, so planar problems in 2D/3D are measured the same way.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "framework/exact/RiemannProblem.hpp"
#include "framework/io/OutputTypes.hpp"

namespace pecm {

inline constexpr std::array<const char*, 4> kErrorFields = {"rho", "u", "p", "e"};

struct RiemannErrors {
  std::size_t count = 0;        // particles in the domain
  std::array<double, 4> l1{};   // rho, u, p, e
  std::array<double, 4> l1n{};  // normalised by the exact range
  double meanAbsRho = 0.0;      // plain mean over the particles of |rho_i - rho_exact(x_i)|
};

RiemannErrors riemannErrors(const RiemannProblem& problem, const io::SnapshotView& s, int D);

// NaN if either matter has no particle.
double interfaceGap(const io::SnapshotView& s, int D, int leftId, int rightId);

// NaN unless both waves of the exact solution are rarefactions.
double centerOverheat(const RiemannProblem& problem, const io::SnapshotView& s, int D,
                      const double* initialX, double spacing);

// What a run measures against a radial problem (RadialMetrics.hpp).
struct RadialReport {
  RiemannErrors errors;  // the L1 errors, u the radial velocity
  double measureRadius = 0.0;
  double shockRadius = 0.0, shockRadiusExact = 0.0;
  double plateauRho = 0.0, plateauRhoExact = 0.0;
  double centerRho = 0.0, centerRhoExact = 0.0;
};

// Everything a run reports about its accuracy and conservation.
struct ErrorReport {
  bool haveExact = false;
  std::string exact;    // "riemann", "noh", "sedov", or empty
  RadialReport radial;  // noh and sedov (errors then holds radial.errors too)
  double time = 0.0;
  double validUntil = 0.0;
  RiemannErrors errors;
  double gapMax = 0.0;
  std::vector<double> gapTimes, gaps;  // at every output
  // Multi-material 2D/3D scenes that are no Riemann problem (InterfaceGap.hpp): gaps holds the
  // largest interface gap at each output, gapMax their maximum; at the end:
  std::size_t interfaceParticles = 0;
  double interfaceGapMean = 0.0, interfaceGapFinal = 0.0;
  // Where the final largest gap is (the first D components; NaN without one).
  std::array<double, 3> interfaceGapFinalAt{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
  double overheat = 0.0;
  double dERel = 0.0;  // (E_end - E_0) / |E_0|
  double dPRel = 0.0;  // |P_end - P_0| / sum_i m_i |v_i|
};

}  // namespace pecm
