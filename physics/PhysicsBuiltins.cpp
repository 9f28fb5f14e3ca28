#include "physics/PhysicsBuiltins.hpp"

#include "physics/boundaries/BufferBoundary.hpp"
#include "physics/boundaries/MirrorBoundaries.hpp"
#include "physics/common/DensitySummation.hpp"
#include "physics/common/VelocityDivergence.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

void registerBuiltinPhysics(Catalog& catalog) {
  catalog.addMethod("sph", "standard SPH, the paper's eqs. (1)-(3), Monaghan viscosity, heat flux",
                    [](const MethodRequirements& req) {
                      std::vector<std::string> modules;
                      if (req.densitySummation) modules.push_back("density-summation");
                      modules.push_back("eos");
                      if (req.heatFlux) modules.push_back("velocity-divergence");
                      modules.push_back("sph-hydro");
                      modules.push_back("kinematics");
                      return modules;
                    });
  catalog.addModule("sph-hydro", "SPH mass, momentum and energy equations (paper eqs. 1-3)",
                    ModuleFactory::of<SphHydro>());
  catalog.addModule("density-summation", "SPH density by summation, rho_i = sum_j m_j W_ij",
                    ModuleFactory::of<DensitySummation>());
  catalog.addModule("velocity-divergence", "SPH estimate of div v (for the heat flux)",
                    ModuleFactory::of<VelocityDivergence>());
  catalog.addBoundary("buffer", "particles continuing the end state beyond the face",
                      BoundaryFactory::of<BufferBoundary>());
  catalog.addBoundary("wall", "reflecting wall (mirror ghosts)",
                      BoundaryFactory::of<WallBoundary>());
  catalog.addBoundary("periodic", "periodic axis (shifted ghosts, wrapping)",
                      BoundaryFactory::of<PeriodicBoundary>());
  catalog.addBoundary("free", "free surface: nothing beyond the face",
                      BoundaryFactory::of<FreeBoundary>());
}

}  // namespace pecm

#include "materials/MaterialsBuiltins.hpp"

namespace pecm {

void registerBuiltins(Catalog& catalog) {
  registerFrameworkBuiltins(catalog);
  registerBuiltinMaterials(catalog);
  registerBuiltinPhysics(catalog);
}

}  // namespace pecm
