#include "framework/time/BinnedLeapfrogIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Communicator.hpp"
#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/time/ButcherTables.hpp"

namespace pecm {

namespace {
constexpr std::uint64_t kTicks = std::uint64_t{1} << BinnedLeapfrogIntegrator::kLevels;
std::uint64_t ticksOf(int bin) {
  return std::uint64_t{1} << (BinnedLeapfrogIntegrator::kLevels - bin);
}
}  // namespace

BinnedLeapfrogIntegrator::BinnedLeapfrogIntegrator(double* state, std::size_t size, std::size_t n,
                                                   int dimension, double t0,
                                                   const IntegratorSettings& settings,
                                                   SubsetRhs rhs, Neighbours neighbours,
                                                   Validate validate, Ranks ranks)
    : TimeIntegrator(t0),
      y_(state),
      size_(size),
      n_(n),
      dim_(static_cast<std::size_t>(dimension)),
      positions_(dim_ * n),
      cfl_(settings.cfl),
      rhs_(std::move(rhs)),
      neighbours_(std::move(neighbours)),
      validate_(std::move(validate)),
      ranks_(std::move(ranks)),
      distributed_(static_cast<bool>(ranks_.toGhosts)),
      p0_(size),
      f0_(size),
      rates_(size),
      drift_(positions_),
      ownStep_(n),
      bin_(n, 0),
      begin_(n, 0),
      length_(n, kTicks) {
  // (A rank of a distributed run may hold no particle.)
  const bool empty = n == 0 && size == 0 && distributed_;
  if (!empty && (n == 0 || size < 2 * positions_ || (size - 2 * positions_) % n != 0)) {
    throw InputError(settings.typeWhere +
                     ": \"leapfrog-bins\" integrates per-particle state only (no external "
                     "energy account: a beam or a burn needs \"leapfrog\" or ARKODE)");
  }
  scalars_ = empty ? 0 : (size - 2 * positions_) / n;
  checkCfl(settings);
  if (settings.step != "cfl") {
    throw InputError(settings.typeWhere +
                     ": \"leapfrog-bins\" takes steps from each particle's stable step "
                     "(integrator.step = \"cfl\"), not \"" +
                     settings.step + "\"");
  }
}

std::string BinnedLeapfrogIntegrator::describe() const {
  return "leapfrog-bins (kick-drift-kick, individual power-of-two steps, limiter 4x, order 2)";
}

double BinnedLeapfrogIntegrator::ticksToTime(std::uint64_t ticks) const {
  if (ticks == kTicks) return cycleEnd_;
  return cycleStart_ + cycleLength_ * std::ldexp(static_cast<double>(ticks), -kLevels);
}

void BinnedLeapfrogIntegrator::evaluate(double t) {
  for (Index i : active_) ownStep_[static_cast<std::size_t>(i)] = kInfinity;
  rhs_(t, y_, rates_.data(), active_, ownStep_.data());
  ++evaluations_;
  updates_ += static_cast<long>(active_.size());
}

int BinnedLeapfrogIntegrator::binFor(std::size_t i) const {
  const double dt = cfl_ * ownStep_[i];
  if (!(dt > 0.0)) {
    std::ostringstream s;
    s << "the stable time step of particle " << idOf(i) << " is " << ownStep_[i] << " at t = " << t_
      << " s";
    throw StepCollapseError(s.str());
  }
  int b = 0;
  while (b < kLevels && cycleLength_ * std::ldexp(1.0, -b) > dt) ++b;
  if (cycleLength_ * std::ldexp(1.0, -b) > dt) {
    std::ostringstream s;
    s << "particle " << idOf(i) << " needs a step of " << dt << " s at t = " << t_
      << " s, below 2^-" << kLevels << " of the cycle's " << cycleLength_ << " s";
    throw StepCollapseError(s.str());
  }
  // A step starts on a multiple of itself.
  while (tick_ % ticksOf(b) != 0) ++b;
  return b;
}

void BinnedLeapfrogIntegrator::setDrift(std::size_t i) {
  const double tau = ticksToTime(begin_[i] + length_[i]) - ticksToTime(begin_[i]);
  for (std::size_t d = 0; d < dim_; ++d) {
    const std::size_t k = dim_ * i + d;
    drift_[k] = p0_[positions_ + k] + 0.5 * tau * f0_[positions_ + k] + f0_[k];
  }
}

void BinnedLeapfrogIntegrator::startSteps() {
  isActive_.assign(n_, 0);
  for (Index i : active_) isActive_[static_cast<std::size_t>(i)] = 1;
  auto ownBins = [&] {
    for (Index i : active_) bin_[static_cast<std::size_t>(i)] = binFor(static_cast<std::size_t>(i));
  };
  if (distributed_) {
    ranks_.section(ownBins);
  } else {
    ownBins();
  }
  limitBins();
  for (Index a : active_) {
    const auto i = static_cast<std::size_t>(a);
    begin_[i] = tick_;
    length_[i] = ticksOf(bin_[i]);
    setDrift(i);
  }
  wakeNeighbours();
}

void BinnedLeapfrogIntegrator::limitBins() {
  // Each active particle's bin is raised to its neighbours' less kLimiterLevels (the active
  // ones' new bins, the others' current ones) until no bin changes (a raise can call for
  // another along a chain; raising a bin keeps the step's start aligned). On ranks, each round
  // starts from the remote ghosts' bins of the round before, until no rank changed one.
  const Communicator& comm = Communicator::world();
  for (;;) {
    if (distributed_) {
      ghostBin_.resize(n_ + ranks_.remoteCount());
      std::copy(bin_.begin(), bin_.end(), ghostBin_.begin());
      ranks_.toGhosts(ghostBin_.data());
    }
    bool changedHere = false;
    for (bool changed = true; changed;) {
      changed = false;
      for (Index a : active_) {
        const auto i = static_cast<std::size_t>(a);
        neighbours_(i, scratch_);
        int b = bin_[i];
        for (Index j : scratch_) b = std::max(b, binOf(j) - kLimiterLevels);
        if (b > bin_[i]) {
          bin_[i] = std::min(b, kLevels);
          changed = changedHere = true;
        }
      }
    }
    if (!distributed_ || !comm.any(changedHere)) return;
  }
}

bool BinnedLeapfrogIntegrator::wake(std::size_t j, int level) {
  if (isActive_[j] || bin_[j] >= level) return false;
  const std::uint64_t spacing = ticksOf(level);
  const std::uint64_t end = (tick_ / spacing + 1) * spacing;
  if (end > begin_[j] + length_[j]) return false;
  length_[j] = end - begin_[j];
  bin_[j] = level;
  setDrift(j);
  return true;
}

void BinnedLeapfrogIntegrator::wakeNeighbours() {
  // An inactive neighbour more than kLimiterLevels bins coarser than particle i ends its step
  // at the next tick of bin b_i - kLimiterLevels (unless it ends sooner), takes that bin, and
  // is then checked against its own neighbours in turn. On ranks a remote neighbour's levels
  // go to its owner (the largest counts) at the end of each round, until no rank woke one.
  const Communicator& comm = Communicator::world();
  woken_.assign(active_.begin(), active_.end());
  for (;;) {
    if (distributed_) ghostLevel_.assign(n_ + ranks_.remoteCount(), 0);
    while (!woken_.empty()) {
      const auto i = static_cast<std::size_t>(woken_.back());
      woken_.pop_back();
      const int level = bin_[i] - kLimiterLevels;
      if (level <= 0) continue;
      neighbours_(i, scratch_);
      for (Index jj : scratch_) {
        const auto j = static_cast<std::size_t>(jj);
        if (j >= n_) {
          ghostLevel_[j] = std::max(ghostLevel_[j], level);
        } else if (wake(j, level)) {
          woken_.push_back(jj);
        }
      }
    }
    if (!distributed_) return;
    ranks_.toOwners(ghostLevel_.data());
    for (std::size_t j = 0; j < n_; ++j) {
      if (ghostLevel_[j] > 0 && wake(j, ghostLevel_[j])) woken_.push_back(static_cast<Index>(j));
    }
    if (!comm.any(!woken_.empty())) return;
  }
}

void BinnedLeapfrogIntegrator::openCycle(double tStop) {
  cycleStart_ = t_;
  cycleEnd_ = tStop;
  cycleLength_ = tStop - t_;
  tick_ = 0;
  open_ = true;
}

void BinnedLeapfrogIntegrator::activateAll() {
  active_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) active_[i] = static_cast<Index>(i);
}

void BinnedLeapfrogIntegrator::startAll() {
  activateAll();
  std::fill(bin_.begin(), bin_.end(), 0);
  startSteps();
}

void BinnedLeapfrogIntegrator::synchronise(double tStop) {
  activateAll();
  evaluate(t_);
  std::copy(y_, y_ + size_, p0_.begin());
  std::copy(rates_.begin(), rates_.end(), f0_.begin());
  for (std::size_t k = 0; k < positions_; ++k) f0_[k] = rates_[k] - y_[positions_ + k];
  haveRates_ = true;
  if (!open_ || tick_ == kTicks) openCycle(tStop);
  startAll();
}

double BinnedLeapfrogIntegrator::step(double tStop) {
  try {
    if (!haveRates_) {
      synchronise(tStop);
    } else if (!open_ || tick_ == kTicks) {
      openCycle(tStop);
      startAll();
    }
    tick();
  } catch (const NonPhysicalStateError& e) {
    // No halving here: the active particles' steps began ticks ago.
    throw StepCollapseError(std::string(e.what()) + " at the tick after t = " + std::to_string(t_) +
                            " s; leapfrog-bins does not retry a step: lower integrator.cfl or "
                            "use \"leapfrog\", which halves it");
  }
  ++steps_;
  return t_;
}

void BinnedLeapfrogIntegrator::tick() {
  std::uint64_t next = kTicks;
  for (std::size_t i = 0; i < n_; ++i) next = std::min(next, begin_[i] + length_[i]);
  // (Ticks count to 2^kLevels: exact as a double.)
  if (distributed_) {
    next = static_cast<std::uint64_t>(Communicator::world().min(static_cast<double>(next)));
  }
  const double t = ticksToTime(next);
  const double dt = t - t_;
  const std::size_t D = dim_, P = positions_;
  // Drift every particle; predict every kicked entry at t.
  parallelBlocks(n_, [&](std::size_t b, std::size_t end) {
    for (std::size_t i = b; i < end; ++i) {
      for (std::size_t d = 0; d < D; ++d) y_[D * i + d] += dt * drift_[D * i + d];
      const double since = t - ticksToTime(begin_[i]);
      for (std::size_t d = 0; d < D; ++d) {
        const std::size_t k = P + D * i + d;
        y_[k] = p0_[k] + since * f0_[k];
      }
      for (std::size_t s = 0; s < scalars_; ++s) {
        const std::size_t k = 2 * P + s * n_ + i;
        y_[k] = p0_[k] + since * f0_[k];
      }
    }
  });
  active_.clear();
  for (std::size_t i = 0; i < n_; ++i) {
    if (begin_[i] + length_[i] == next) active_.push_back(static_cast<Index>(i));
  }
  evaluate(t);
  // Close the active particles' steps: the end kick, and the new step's start.
  parallelFor(active_.size(), [&](std::size_t a) {
    const auto i = static_cast<std::size_t>(active_[a]);
    const double tau = t - ticksToTime(begin_[i]);
    auto close = [&](std::size_t k) {
      y_[k] = p0_[k] + 0.5 * tau * (f0_[k] + rates_[k]);
      f0_[k] = rates_[k];
      p0_[k] = y_[k];
    };
    for (std::size_t d = 0; d < D; ++d) {
      const std::size_t k = D * i + d;
      // w: the position rate beyond the velocity the evaluation saw.
      f0_[k] = rates_[k] - y_[P + k];
      p0_[k] = y_[k];
      close(P + k);
    }
    for (std::size_t s = 0; s < scalars_; ++s) close(2 * P + s * n_ + i);
  });
  t_ = t;
  lastStep_ = dt;
  tick_ = next;
  if (validate_) validate_(t_, y_);
  if (tick_ < kTicks) startSteps();
}

}  // namespace pecm
