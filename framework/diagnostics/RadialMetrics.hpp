#pragma once
// Errors of a run against a radial reference problem (Noh, Sedov; docs/metrics.md), on one
// snapshot, over the particles within R_m = problem.measureRadius(t) of the center:
//   L1_q  = sum_i V_i |q_i - q_exact(r_i, t)| / sum_i V_i, q in rho, u (the radial velocity
//           v_i . (x_i - c) / r_i), p, e; L1n_q = L1_q / (max - min of the exact q on [0, R_m]);
//   shock radius: the density binned in shells of width `bin` (the plain mean of the particles
//           in each), and the outermost radius where that profile crosses halfway between the
//           exact pre-shock density and the profile's peak, interpolated linearly between the
//           shells' mid radii (a shock smeared symmetrically has its half-height at the shock);
//           NaN without a crossing inside R_m;
//   plateau: Noh: the mean density of the particles at 0.3 R_s < r < 0.7 R_s (R_s exact), whose
//           exact value is the post-shock density; Sedov: the profile's peak, exact the strong
//           shock jump rho0 (gamma + 1) / (gamma - 1);
//   center: the mean density of the particles within 0.2 R_s (at least the nearest one), and
//           the mean of the exact density at their radii: Noh's wall-heating deficit is
//           1 - center / exact.
#include "framework/diagnostics/ErrorMetrics.hpp"
#include "framework/exact/RadialProblem.hpp"

namespace pecm {

RadialReport radialErrors(const RadialProblem& problem, const io::SnapshotView& s, int D,
                          double bin);

}  // namespace pecm
