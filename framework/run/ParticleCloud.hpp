#pragma once
// The one particle cloud that all substantial matters share, as named structure-of-arrays
// fields. The integrated state (x, v, rho, e) is one contiguous buffer laid out
// [x (D n) | v (D n) | rho (n) | e (n) | external (0 or 1)], vectors particle-major, which
// ARKODE's N_Vector wraps in place. `external` is the energy that sources outside the particles
// have added (present only when a module writes Field::ExternalEnergy). Constant and derived
// per-particle arrays hold the real particles, then the ghosts.
#include <cstdint>
#include <vector>

#include "framework/module/GhostSet.hpp"

namespace pecm {

template <int D>
struct StateLayout {
  std::size_t n = 0;
  std::size_t extra = 0;  // 1 with an external-energy account
  std::size_t size() const { return (2 * D + 2) * n + extra; }
  double* external(double* y) const { return extra ? y + (2 * D + 2) * n : nullptr; }
  const double* external(const double* y) const { return extra ? y + (2 * D + 2) * n : nullptr; }
  double* x(double* y) const { return y; }
  double* v(double* y) const { return y + D * n; }
  double* rho(double* y) const { return y + 2 * D * n; }
  double* e(double* y) const { return y + (2 * D + 1) * n; }
  const double* x(const double* y) const { return y; }
  const double* v(const double* y) const { return y + D * n; }
  const double* rho(const double* y) const { return y + 2 * D * n; }
  const double* e(const double* y) const { return y + (2 * D + 1) * n; }
};

template <int D>
struct ParticleCloud {
  StateLayout<D> layout;
  std::vector<double> state;  // the integrated state, layout above

  // Per particle, real then ghost.
  std::vector<double> m;             // mass, kg
  std::vector<double> h;             // smoothing length, m
  std::vector<std::int32_t> matter;  // matter id
  std::vector<double> p;             // pressure, Pa (derived)
  std::vector<double> c;             // sound speed, m/s (derived)
  // Real particles only.
  std::vector<std::int64_t> id;  // stable particle id
  // Where the particle was made: 0 in the scene's domain (its matter's region), 1 in a buffer
  // beyond it (BufferBoundary). Snapshots carry it (`region`) so that plots and metrics can
  // tell the buffers' particles from the domain's.
  std::vector<std::int32_t> region;

  GhostSet<D> ghosts;

  std::size_t size() const { return layout.n; }
  double* x() { return layout.x(state.data()); }
  double* v() { return layout.v(state.data()); }
  double* rho() { return layout.rho(state.data()); }
  double* e() { return layout.e(state.data()); }
  const double* x() const { return layout.x(state.data()); }
  const double* v() const { return layout.v(state.data()); }
  const double* rho() const { return layout.rho(state.data()); }
  const double* e() const { return layout.e(state.data()); }
};

}  // namespace pecm
