#pragma once
// What a physics-module factory gets to build its module: the scene, the substantial matters
// (ordered by id), the kernel and its support radius.
#include <vector>

#include "framework/kernels/Kernels.hpp"

namespace pecm {

class Catalog;
class SceneNode;
class SubstantialMatter;
struct Scene;

template <int D>
struct RunSetup {
  const Scene& scene;
  const Catalog& catalog;
  const std::vector<const SubstantialMatter*>& matters;
  KernelVariant kernel;
};

// What the matters of a scene switch on; a method uses it to name only the modules it needs.
struct MethodRequirements {
  bool viscosity = false;
  bool heatFlux = false;
  bool velocityAdjustment = false;
};

}  // namespace pecm
