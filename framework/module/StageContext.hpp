#pragma once
// Everything a physics module sees during one right-hand-side evaluation: the stage state (x,
// v, rho, e of the real particles in place in ARKODE's stage vector; position(j), velocity(j),
// density(j), energy(j) of any particle j from the ghost set's contiguous real-then-ghost copy,
// refreshed every stage), the per-particle constants and derived fields, the neighbour lists,
// the kernel, and the rates that modules add to (zeroed by the scheduler before the first
// module runs).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "framework/base/Types.hpp"
#include "framework/kernels/Kernels.hpp"
#include "framework/module/Fields.hpp"
#include "framework/module/GhostSet.hpp"
#include "framework/neighbors/NeighborList.hpp"

namespace pecm {

template <int D>
struct StageContext {
  double t = 0.0;
  std::size_t n = 0;     // real particles
  std::size_t nAll = 0;  // real + ghosts

  // Stage state of the real particles (views into the stage vector).
  const double* x = nullptr;
  const double* v = nullptr;
  const double* rho = nullptr;
  const double* e = nullptr;
  const std::int64_t* id = nullptr;  // stable particle ids (real particles)
  // Mutable so that a module replacing a state field (density summation) refreshes the ghosts.
  GhostSet<D>* ghosts = nullptr;

  // Per particle, real then ghost.
  const double* m = nullptr;
  const double* h = nullptr;
  const std::int32_t* matter = nullptr;
  double* p = nullptr;
  double* c = nullptr;
  // Derived scalar fields (null unless a module writes them), real then ghost.
  std::array<double*, kMaxFields> derived{};

  const NeighborList<D>* neighbors = nullptr;
  KernelVariant kernel;

  // Individual time steps (BinnedLeapfrogIntegrator): if `subset`, the real particles whose
  // rates this evaluation must give, in ascending order (maybe none on a rank of a
  // distributed run); otherwise all n. The others' rates may be left zero and their derived
  // fields as their last evaluation left them. A module that honours it says so
  // (PhysicsModule::evaluatesSubsets).
  bool subset = false;
  std::span<const Index> active;
  // Per real particle, null unless the integrator asks: each active particle's stable step at
  // Courant number 1 from its own rates (the modules that limit the step take the minimum
  // with what is there, +inf before the first).
  double* ownStep = nullptr;
  // The k-th particle whose rates are wanted, k < owners().
  std::size_t owners() const { return subset ? active.size() : n; }
  std::size_t owner(std::size_t k) const {
    return subset ? static_cast<std::size_t>(active[k]) : k;
  }

  // Rates of the real particles; modules add to them.
  double* dx = nullptr;
  double* dv = nullptr;
  double* drho = nullptr;
  double* de = nullptr;
  // Rate of the external energy account (W; per unit length in 2D, per unit area in 1D): a
  // module that adds energy from outside the particles adds its power here. Null unless some
  // module writes Field::ExternalEnergy.
  double* dExternal = nullptr;

  // Any particle j, real or ghost (the ghost set's contiguous copy of this stage's state).
  Eigen::Map<const Vec<D>> position(Index j) const {
    return Eigen::Map<const Vec<D>>(ghosts->xAll() + D * static_cast<std::size_t>(j));
  }
  Eigen::Map<const Vec<D>> velocity(Index j) const {
    return Eigen::Map<const Vec<D>>(ghosts->vAll() + D * static_cast<std::size_t>(j));
  }
  double density(Index j) const { return ghosts->rhoAll()[static_cast<std::size_t>(j)]; }
  double energy(Index j) const { return ghosts->eAll()[static_cast<std::size_t>(j)]; }
  // V_j = m_j / rho_j (computed once per stage, and again after a density summation).
  double volume(Index j) const { return ghosts->volumeAll()[static_cast<std::size_t>(j)]; }
  double* field(Field f) const { return derived[static_cast<std::size_t>(f.id())]; }
  // V_j = m_j / rho_j of every particle, real then ghost, read in place (the ghost set's,
  // valid for the whole stage).
  std::span<const double> volumes() const { return {ghosts->volumeAll(), nAll}; }
};

}  // namespace pecm
