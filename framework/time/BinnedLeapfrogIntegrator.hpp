#pragma once
// Kick-drift-kick leapfrog with individual time steps on power-of-two bins (Springel 2005,
// MNRAS 364, section 5; SWIFT's time bins), with the time-step limiter of Saitoh & Makino
// (2009) and the wake-up of Durier & Dalla Vecchia (2012). docs/decisions.md, "Individual time
// steps", derives it and says how it coexists with ARKODE.
//
// A cycle runs from a synchronisation time T0 to the next stop time T0 + Delta (an output),
// on a grid of 2^kLevels ticks. Particle i takes steps tau_i = Delta 2^-b_i (its bin b_i,
// the smallest with tau_i <= cfl dt_i, dt_i its own stable step at Courant number 1), each
// starting on a multiple of tau_i. Over a step from t0 with kicked entries p0 (velocity,
// density, energy) and rates f0 of its last evaluation:
//   drift   x <- x + (t' - t) (v0 + tau/2 a0 + w0)   every particle, every tick t -> t'
//   predict p(t) = p0 + (t - t0) f0                  every particle, for the forces
//   kick    p1 = p0 + tau/2 (f0 + f1)                at the step's end, f1 evaluated there
// (w0: the position rate beyond the velocity, XSPH; 0 otherwise). A tick evaluates only the
// particles whose step ends there (the active ones), against the others' drifted and
// predicted state. With one bin this is LeapfrogIntegrator's step (to round-off: the sums are
// grouped differently).
// Limiter: a particle's bin is at least its neighbours' less 2 (steps within a factor 4), and
// an inactive neighbour of a particle 3 or more bins finer is woken: its step is cut at the
// next tick of that finer bin less 2 (its bin becomes that bin, also when its step ends there
// already), and its end kick takes the shortened step. Both are the least fixed points of
// monotone rules, so the bins do not depend on the order in which particles are visited: a
// distributed run reaches the one-rank bins by rounds of exchanges (docs/decisions.md).
// Conservation: a pair's two impulses are equal and opposite only while both particles are in
// one bin; across bins momentum and energy are conserved to the integration error (stated and
// measured in docs/multid.md).
// reset() ends every step at the current tick (the state there, predicted for the inactive
// ones, becomes a restart point) and evaluates all; stop times are synchronisation points of
// every particle.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "framework/base/Types.hpp"
#include "framework/scene/Scene.hpp"
#include "framework/time/TimeIntegrator.hpp"

namespace pecm {

class BinnedLeapfrogIntegrator : public TimeIntegrator {
 public:
  // The rates of the `active` particles (ascending) at state y, and each one's own stable
  // step at Courant number 1 in ownStep (set to +inf before the call).
  using SubsetRhs = std::function<void(double t, const double* y, double* ydot,
                                       std::span<const Index> active, double* ownStep)>;
  // The real particles in i's neighbour list (ghosts as their sources), into `out`.
  using Neighbours = std::function<void(std::size_t i, std::vector<Index>& out)>;
  // A distributed run's halo as the limiter and the wake-up see it: a particle's neighbours may
  // be remote ghosts (indices n + r, r < remoteCount()). toGhosts fills the remote ghosts'
  // entries of a per-point array (n reals then the remote ghosts) from their owners; toOwners
  // sends them back, each owner's entry becoming the largest of its own and those returned;
  // section runs a part as a collective section (a throw on one rank is a throw on all); id
  // names a particle in messages. All empty on one rank.
  struct Ranks {
    std::function<std::size_t()> remoteCount;
    std::function<void(int*)> toGhosts;
    std::function<void(int*)> toOwners;
    std::function<void(const std::function<void()>&)> section;
    std::function<std::int64_t(std::size_t)> id;
  };
  // Bins 0 .. kLevels: a step as short as Delta 2^-kLevels.
  static constexpr int kLevels = 40;
  // Neighbours' bins differ by at most this (a factor 4 in their steps).
  static constexpr int kLimiterLevels = 2;

  // The state holds n particles: D n coordinates, D n velocities, then (size - 2 D n) / n
  // scalars per particle, each a block of n.
  BinnedLeapfrogIntegrator(double* state, std::size_t size, std::size_t n, int dimension, double t0,
                           const IntegratorSettings& settings, SubsetRhs rhs, Neighbours neighbours,
                           Validate validate = {}, Ranks ranks = {});

  double step(double tStop) override;
  void reset() override { haveRates_ = false; }
  // The positions are drifted in place: a wrap by a period keeps them.
  void wrapped() override {}

  long rhsEvaluations() const override { return evaluations_; }
  long particleUpdates(std::size_t) const override { return updates_; }
  std::string describe() const override;
  // p0, f0, the rates, the drift velocities, and per particle its own step and its bin's
  // begin and length (counted as reals).
  long workspaceReals() const override {
    return static_cast<long>(3 * size_ + positions_ + 3 * n_);
  }
  int order() const override { return 2; }

  // The bin of each particle (tests, diagnostics), and the time its step ends.
  const std::vector<int>& bins() const { return bin_; }
  double stepEnd(std::size_t i) const { return ticksToTime(begin_[i] + length_[i]); }
  // The step of bin b in the current cycle.
  double binStep(int b) const { return cycleLength_ * std::ldexp(1.0, -b); }

 private:
  // Evaluates every particle at the current state and starts all their steps at this tick.
  void synchronise(double tStop);
  // Opens a cycle from t_ to tStop (tick 0).
  void openCycle(double tStop);
  // Makes every particle active.
  void activateAll();
  // Starts every particle's step at this tick, from its own step and the limiter.
  void startAll();
  // Advances to the next tick that ends some particle's step.
  void tick();
  // Evaluates the particles in active_ at time t; their new rates go to rates_.
  void evaluate(double t);
  // Starts a new step at tick_ for the particles in active_ (their p0, f0 are set).
  void startSteps();
  // The limiter on the active particles' bins, then the wake-up of their neighbours.
  void limitBins();
  void wakeNeighbours();
  // Cuts inactive particle j's step at the next tick of `level`; true if its bin rose.
  bool wake(std::size_t j, int level);
  // The bin of point j of a neighbour list (a remote ghost's from ghostBin_).
  int binOf(Index j) const {
    const auto k = static_cast<std::size_t>(j);
    return k < n_ ? bin_[k] : ghostBin_[k];
  }
  std::int64_t idOf(std::size_t i) const {
    return ranks_.id ? ranks_.id(i) : static_cast<std::int64_t>(i);
  }
  int binFor(std::size_t i) const;
  double ticksToTime(std::uint64_t ticks) const;
  void setDrift(std::size_t i);

  double* y_;
  std::size_t size_, n_, dim_, positions_, scalars_;
  double cfl_;
  SubsetRhs rhs_;
  Neighbours neighbours_;
  Validate validate_;
  Ranks ranks_;
  bool distributed_;
  std::vector<double> p0_;     // every entry at the start of its particle's step
  std::vector<double> f0_;     // their rates there (positions: w, the rate beyond v)
  std::vector<double> rates_;  // the latest evaluation's (active particles only)
  std::vector<double> drift_;  // per particle, D: the drift velocity of its step
  std::vector<double> ownStep_;
  std::vector<int> bin_;
  std::vector<int> ghostBin_, ghostLevel_;     // per point (n reals, then the remote ghosts)
  std::vector<std::uint64_t> begin_, length_;  // in ticks
  std::vector<Index> active_;
  std::vector<Index> scratch_, woken_;
  std::vector<char> isActive_;
  double cycleStart_ = 0.0, cycleLength_ = 0.0, cycleEnd_ = 0.0;
  std::uint64_t tick_ = 0;
  bool open_ = false;
  bool haveRates_ = false;
  long evaluations_ = 0;
  long updates_ = 0;
};

}  // namespace pecm
