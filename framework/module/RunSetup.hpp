#pragma once
// What a physics-module factory gets to build its module: the scene, the substantial matters
// (ordered by id), the kernel, and what the scene switches on.
#include <cstddef>
#include <vector>

#include "framework/kernels/Kernels.hpp"
#include "framework/module/Fields.hpp"

namespace pecm {

// What the scene switches on; a method uses it to name only the modules it needs.
struct MethodRequirements {
  bool viscosity = false;
  bool heatFlux = false;
  bool velocityAdjustment = false;
  // discretization.density = "summation": rho_i = sum_j m_j W_ij replaces the continuity
  // equation (the state's rho is then set from the summation after every step).
  bool densitySummation = false;
};

// What a method's equations presuppose of the discretization, which the run then sets (a
// scene that sets it otherwise is bad input): grad-h SPH solves each h with its summed density.
struct MethodNeeds {
  bool densitySummation = false;  // discretization.density = "summation"
  bool variableH = false;         // discretization.smoothing = "density"
  // The default of discretization.summation_start under summation ("energy", "pressure" or
  // "mass").
  const char* summationStart = "energy";
};

class Matter;
class SceneNode;
class SubstantialMatter;
struct Scene;

template <int D>
struct RunSetup {
  const Scene& scene;
  const std::vector<const SubstantialMatter*>& matters;
  KernelVariant kernel;
  MethodRequirements requirements;
  // The virtual matter a source module acts for (a beam's deposition), else null.
  const Matter* source = nullptr;
  // The [[module]] table that names the module (its options), else null.
  const SceneNode* options = nullptr;
  // The run's fields (the framework's and the registered ones), to look a field up by name.
  const FieldRegistry* fields = nullptr;
  // The grid spacing of the scene's lattice (m).
  double dx = 0.0;
  // The initial positions (D per particle) and matter ids of every particle of the run,
  // indexed by particle id (a burn's lighting times): on every rank of a distributed run the
  // whole cloud's, as particles may come to it from any other.
  const double* initialX = nullptr;
  const std::int32_t* initialMatter = nullptr;
  std::size_t particles = 0;
  // The method the modules are built for, whose option table ([pecm], [crksph], ...) they
  // read: the scene's, or another method's when its table is checked (SimulationModules.cpp).
  std::string method = {};
};

}  // namespace pecm
