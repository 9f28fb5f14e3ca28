#pragma once
// A boundary condition on one face (axis, side) of the scene's domain. Buffers extend the
// regions of the matters at the face before particles are made; walls and periodic faces add
// ghost images at each neighbour rebuild; periodic faces also wrap particles that left the box,
// walls reflect those that crossed them.
#include <string>
#include <vector>

#include "framework/core/Region.hpp"
#include "framework/module/GhostSet.hpp"

namespace pecm {

class SceneNode;
class SubstantialMatter;
struct Scene;

template <int D>
struct BoundarySetup {
  const Scene& scene;
  int axis;
  int side;  // 0: low face, 1: high face
  Region domain;
};

template <int D>
class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual std::string name() const = 0;
  // Grows the fill regions of matters touching this face (fill[k] belongs to matters[k]).
  virtual void extendRegions(const std::vector<const SubstantialMatter*>& /*matters*/,
                             std::vector<Region>& /*fill*/, double /*spacing*/,
                             double /*range*/) const {}
  // Adds images of the points within `range` of the face: the n real particles (positions x)
  // and the ghosts already in `ghosts` (positions current), so corners get images of images.
  virtual void makeGhosts(const double* /*x*/, std::size_t /*n*/, double /*range*/,
                          GhostSet<D>& /*ghosts*/) const {}
  // Moves particles that left a periodic box back into it; true if any moved.
  virtual bool wrap(double* /*x*/, std::size_t /*n*/) const { return false; }
  // Reflects particles that crossed a wall back into the domain (position mirrored, normal
  // velocity reversed); true if any moved.
  virtual bool reflect(double* /*x*/, double* /*v*/, std::size_t /*n*/) const { return false; }
};

}  // namespace pecm
