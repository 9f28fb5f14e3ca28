#pragma once
// Exact solution of the 1D Riemann problem of the Euler equations with a different EOS on each
// side (docs/exact-riemann.md). With f_K(p) the velocity change across the wave into side K,
//   shock (p > p_K):        f_K = sqrt((p - p_K)(1/rho_K - 1/rho_K*))   (Hugoniot.hpp)
//   rarefaction (p <= p_K): f_K = -integral_p^p_K dp' / (rho c)          (Isentrope.hpp)
// the star pressure solves f_L(p) + f_R(p) + u_R - u_L = 0 (TOMS 748 on a bracket), and
// u* = u_L - f_L(p*) = u_R + f_R(p*). Each side expands at most to its lowest pressure: its
// floor (a fluid that cavitates at p_floor) or the end of its isentrope (vacuum, or the
// spinodal c = 0 of an EOS in tension). If even there the two sides separate, a cavity opens
// between two free surfaces moving at u_L + w_L and u_R - w_R. Thermodynamics is always the
// consistent one (Eos::consistentSoundSpeed2), whatever sound speed the numerics use.
#include <limits>
#include <string>

#include "framework/core/Eos.hpp"

namespace pecm {

struct FluidState {
  double rho = 0.0;
  double u = 0.0;
  double p = 0.0;
  double e = 0.0;
};

struct RiemannSide {
  const Eos* eos = nullptr;
  double rho = 0.0;
  double u = 0.0;
  double e = 0.0;
  // Lowest pressure the material sustains (-infinity: down to the end of its isentrope).
  double pressureFloor = -std::numeric_limits<double>::infinity();
};

class ExactRiemannSolver {
 public:
  enum class Wave { Shock, Rarefaction };
  struct SideSolution {
    Wave wave = Wave::Rarefaction;
    FluidState outer;     // the initial state
    FluidState star;      // the state next to the contact (or free surface)
    double cOuter = 0.0;  // consistent sound speeds
    double cStar = 0.0;
    double head = 0.0;          // shock: the shock speed; rarefaction: the head characteristic
    double tail = 0.0;          // shock: the shock speed; rarefaction: the tail characteristic
    bool floorReached = false;  // expanded to its floor or the end of its isentrope
  };

  ExactRiemannSolver(const RiemannSide& left, const RiemannSide& right);

  const SideSolution& left() const { return left_; }
  const SideSolution& right() const { return right_; }
  bool cavity() const { return cavity_; }
  double pStar() const { return left_.star.p; }
  double uStar() const { return 0.5 * (left_.star.u + right_.star.u); }
  // Fastest signal speeds to the left and right (for the time a wave reaches the domain ends).
  double leftmostSpeed() const { return left_.head; }
  double rightmostSpeed() const { return right_.head; }

  // The state at similarity coordinate xi = (x - x0) / t. In a cavity rho = p = e = 0, u = xi.
  FluidState sample(double xi) const;
  // The velocity change f_K(p) across the wave into side K (0 left, 1 right).
  double waveFunction(int side, double p) const;

  // Wave pattern, star states and wave speeds as text.
  std::string describe() const;

 private:
  FluidState sampleFan(int side, double xi) const;
  void finishSide(int side, double p);

  RiemannSide in_[2];
  SideSolution left_, right_;
  bool cavity_ = false;
};

}  // namespace pecm
