#pragma once
// Per-step checks of a run that a stage check cannot see (reliability; docs/stability.md):
//  - particle order in 1D: neighbouring particles (in the order of their initial positions)
//    must not pass each other by more than order_tolerance of their mean smoothing length; in a
//    periodic domain the order is cyclic;
//  - step collapse: the stable step below `collapse` of the run's first one.
// Each failed check throws UnstableError naming the particle(s), matter, quantity, time and step
// and the likely cause. (Non-finite values, non-positive density and energies below the EOS's
// bound are checked at every stage and step end by checkPhysicalState.)
#include <string>
#include <vector>

#include "framework/core/SubstantialMatter.hpp"
#include "framework/run/ParticleCloud.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm {

template <int D>
class RunGuards {
 public:
  // period: the length of a periodic 1D domain (0: not periodic).
  RunGuards(const GuardSettings& settings, const std::vector<const SubstantialMatter*>& matters,
            double period);

  // Records the order of the particles' initial positions x0 (1D, n particles).
  void start(const double* x0, std::size_t n);
  // Checks the state after an accepted step; stableDt is the step's stable step at Courant
  // number 1, stepLimitText what set it. Throws UnstableError.
  // What most likely drove a run at Courant number cfl into trouble (for the stop messages).
  static std::string likelyCause(double cfl);
  long inversionSteps() const { return inversionSteps_; }
  double deepestInversion() const { return maxDepth_; }
  // After the cloud was reordered (a mass transfer): particle i is now particle to[i].
  void renumber(const std::vector<Index>& to) {
    for (Index& i : order_) i = to[static_cast<std::size_t>(i)];
  }
  void afterStep(const ParticleCloud<D>& cloud, double t, long step, double stableDt, double cfl,
                 const std::string& stepLimitText);

 private:
  void checkOrder(const ParticleCloud<D>& cloud, double t, long step);

  GuardSettings settings_;
  const std::vector<const SubstantialMatter*>& matters_;
  double period_;            // 0: not periodic
  long inversionSteps_ = 0;  // steps that ended with some neighbours out of order
  double maxDepth_ = 0.0;    // deepest passing, in mean smoothing lengths of the pair
  std::vector<Index> order_;
  double firstStableDt_ = 0.0;
};

}  // namespace pecm
