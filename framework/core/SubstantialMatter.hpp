#pragma once
// SubstantialMatter: matter with mass, represented by a contiguous range of particles of the one
// cloud that all substantial matters share (no contact algorithm, PECM principles 1 and 3).
// It owns its EOS and its modularizing factors (principle 2). Derived classes add what is
// special to a kind of matter (a fluid's cavitation rule, a solid's strength, ...).
//
// Usage (one [[matter]] table of a scene):
//   [[matter]]
//   name = "metal"              class = "fluid"
//   region = { x = [-1.0, 0.0] }            # y = [..], z = [..] in 2D/3D; or any Shape
//   rho = 15750.0                           # kg/m^3
//   p = 1.0e6                               # Pa; or e = 15.87 (J/kg), exactly one of the two
//   v = 0.0                                 # m/s; an array of D numbers in 2D/3D, or a
//                                           # radial field v = speed (x - center) / |x - center|:
//   v = { radial = -1.0, center = [0.0, 0.0] }   # (center: the origin by default)
//   hot_spot = { energy = 0.25, radius = 0.02, center = [0.0, 0.0] }   # optional: J (J/m in
//                                           # 2D, J/m^2 in 1D) added to e, uniformly per unit mass,
//                                           # over the matter's particles within radius of center;
//                                           # profile = "gaussian": as exp(-r^2 / (2 radius^2))
//   eos = { type = "linear-mie-gruneisen", c0 = 1290.0, gamma = 5.0 }
//   factors = { alpha = 1.0, beta = 2.0, eps = 0.01, g1 = 0.1, g2 = 0.2, eta = 0.01,
//               delta = 0.5, theta = 0.01 }  # optional: the paper's Table 3 by default
// Without `region` the matter starts empty (no e, p, v or hot_spot; rho is its EOS's reference
// density): it receives particles by mass transfer, as an explosive's products do.
#include <array>
#include <memory>
#include <optional>
#include <span>

#include "framework/base/Types.hpp"
#include "framework/core/Eos.hpp"
#include "framework/core/Matter.hpp"
#include "framework/core/ModularizingFactors.hpp"
#include "framework/core/Region.hpp"
#include "framework/core/Shape.hpp"
#include "framework/core/StrengthModel.hpp"

namespace pecm {

class SceneNode;
struct BuildContext;

class SubstantialMatter : public Matter {
 public:
  SubstantialMatter(const SceneNode& node, const BuildContext& context);
  bool isSubstantial() const final { return true; }
  std::string describe() const override;

  const Eos& eos() const { return *eos_; }
  const ModularizingFactors& factors() const { return factors_; }
  // A matter without region starts with no particles and receives them by mass transfer (the
  // products of an explosive's burn); it has no shape, no initial state and no region.
  bool startsEmpty() const { return !shape_; }
  const Shape& shape() const { return *shape_; }
  // The box holding the shape (the shape itself when isBox()).
  const Region& region() const { return region_; }
  bool isBox() const { return !shape_ || shape_->isBox(); }
  double initialDensity() const { return rho0_; }
  double initialEnergy() const { return e0_; }
  double initialPressure() const { return eos_->pressure(rho0_, e0_); }
  // The uniform initial velocity (zero under a radial field).
  const std::array<double, 3>& initialVelocity() const { return v0_; }
  struct RadialVelocity {
    Point3 center{0.0, 0.0, 0.0};
    double speed = 0.0;  // > 0 outwards
  };
  const std::optional<RadialVelocity>& radialVelocity() const { return radial_; }
  // The velocity at t = 0 at x: uniform, or the radial field (zero at its center).
  Point3 initialVelocityAt(const Point3& x) const;
  struct HotSpot {
    Point3 center{0.0, 0.0, 0.0};
    double radius = 0.0;
    double energy = 0.0;
    // profile = "gaussian": e += A exp(-|x - c|^2 / (2 radius^2)) over all the matter's
    // particles, A such that the particles get `energy` in all (a smooth pulse).
    bool gaussian = false;
  };
  const std::optional<HotSpot>& hotSpot() const { return hotSpot_; }

  // The particles [begin, end) of the shared cloud that belong to this matter.
  Index begin() const { return begin_; }
  Index end() const { return end_; }
  void setParticleRange(Index begin, Index end) {
    begin_ = begin;
    end_ = end;
  }

  // The strength model of a solid (materials/Solid.hpp); null for a matter without strength.
  virtual const StrengthModel* strength() const { return nullptr; }

  // Lowest pressure the matter sustains (exact solutions expand it no further); -infinity by
  // default: the EOS as it is, tension included.
  virtual double pressureFloor() const { return -kInfinity; }

  // Pressure and sound speed of this matter's particles; the EOS by default. Called on
  // disjoint blocks of the particles from several threads at once: it must not write shared
  // state (Eos::evaluate likewise).
  virtual void updateState(std::span<const double> rho, std::span<const double> e,
                           std::span<double> p, std::span<double> c) const;

 protected:
  void readFactors(const SceneNode& node);

  std::unique_ptr<Eos> eos_;
  ModularizingFactors factors_;

 private:
  std::shared_ptr<const Shape> shape_;
  Region region_;
  double rho0_ = 0.0;
  double e0_ = 0.0;
  std::array<double, 3> v0_{0.0, 0.0, 0.0};
  std::optional<RadialVelocity> radial_;
  std::optional<HotSpot> hotSpot_;
  Index begin_ = 0;
  Index end_ = 0;
};

}  // namespace pecm
