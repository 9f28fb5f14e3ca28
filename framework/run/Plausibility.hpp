#pragma once
// The checks a scene passes before it runs (`pecm check`, and `pecm run` before its first
// step), for mistakes that would otherwise run silently (docs/decisions.md, "Plausibility
// checks"). Each finding names the scene key it comes from:
//   - fewer than kFewAcross (10) particles across a matter's region along an axis (a region
//     thinner than one kernel support is bad input already: Simulation::buildParticles);
//   - an initial density more than a factor of 2 from the EOS's reference density (a unit slip,
//     g/cm^3 for kg/m^3);
//   - an initial sound speed that is not finite or above 1e5 m/s (no matter's is);
//   - buffers sized for a shorter time than t_end (a restart to a later t_end);
//   - a run-time estimate above an hour.
// With --strict every finding is an error (exit 2); otherwise a warning.
#include <string>
#include <vector>

#include "framework/run/Simulation.hpp"

namespace pecm {

inline constexpr double kFewAcross = 10.0;
inline constexpr double kLongRunSeconds = 3600.0;

// The run-time estimate: steps from the CFL step of the initial state,
// cfl * min h / (2.2 c + 3.4 |v|) (the hydro's signal speed at alpha = 1, beta = 2, mu ~ |v|),
// right-hand sides per step from the integrator, and a cost per particle and right-hand side
// measured on the reference machine (docs/benchmarks.md, "The run-time estimate").
struct RunEstimate {
  std::size_t particles = 0;
  double steps = 0.0;
  double rhsPerStep = 0.0;
  double nanosecondsPerParticleRhs = 0.0;
  double seconds = 0.0;
  std::string describe() const;
};

struct Plausibility {
  std::vector<std::string> findings;  // "file:line:column: key: what"
  RunEstimate estimate;
};

template <int D>
Plausibility checkPlausibility(const Simulation<D>& simulation, const Scene& scene);

// The cost per particle and right-hand side that the estimate takes for a method in D dims.
double estimatedCostNs(const std::string& method, int dimension);

}  // namespace pecm
