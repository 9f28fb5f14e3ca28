#include "physics/PhysicsBuiltins.hpp"

#include "physics/beam/BeamDeposition.hpp"
#include "physics/boundaries/BufferBoundary.hpp"
#include "physics/boundaries/MirrorBoundaries.hpp"
#include "physics/burn/ProgramBurn.hpp"
#include "physics/common/DensitySummation.hpp"
#include "physics/common/VelocityDivergence.hpp"
#include "physics/conduction/HeatConduction.hpp"
#include "physics/crksph/CrkHydro.hpp"
#include "physics/cspm/CspmHydro.hpp"
#include "physics/msph/MsphHydro.hpp"
#include "physics/pecm/PecmHydro.hpp"
#include "physics/rkpm/RkpmHydro.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

void registerBuiltinPhysics(Catalog& catalog) {
  // The SPH family: the same module list around each method's hydro module.
  auto sphFamily = [](const char* hydro) {
    return [hydro](const MethodRequirements& req) {
      std::vector<std::string> modules;
      if (req.densitySummation) modules.push_back("density-summation");
      modules.push_back("eos");
      if (req.heatFlux) modules.push_back("velocity-divergence");
      modules.push_back(hydro);
      modules.push_back("kinematics");
      return modules;
    };
  };
  catalog.addMethod("sph", "standard SPH, the paper's eqs. (1)-(3), Monaghan viscosity, heat flux",
                    sphFamily("sph-hydro"));
  catalog.addMethod("rkpm",
                    "difference-form SPH equations with the reproducing-kernel gradient of order "
                    "n_c ([rkpm] order)",
                    sphFamily("rkpm-hydro"));
  catalog.addMethod("cspm", "difference-form equations with CSPM's corrected first derivative",
                    sphFamily("cspm-hydro"));
  catalog.addModule("sph-hydro", "SPH mass, momentum and energy equations (paper eqs. 1-3)",
                    ModuleFactory::of<PlainSphHydro>());
  catalog.addMethod(
      "msph",
      "difference-form SPH equations with MSPH's gradient (simultaneous f, grad f, Hessian)",
      sphFamily("msph-hydro"));
  catalog.addModule("msph-hydro", "SPH equations with MSPH gradients",
                    ModuleFactory::of<MsphHydro>());
  catalog.addMethod("pecm",
                    "PECM as printed (Ma & Zhao 2017): mass-weighted momentum kernel, p_j, "
                    "modularizing factors Pi, H, Phi",
                    sphFamily("pecm-hydro"));
  catalog.addMethod("pecm-consistent",
                    "PECM with p_j - p_i in the momentum equation (keeps a pressure "
                    "equilibrium at rest)",
                    sphFamily("pecm-hydro"));
  catalog.addMethod("crksph", "conservative reproducing-kernel SPH (Frontiere, Raskin & Owen 2017)",
                    [](const MethodRequirements& req) {
                      std::vector<std::string> modules;
                      if (req.densitySummation) modules.push_back("density-summation");
                      modules.push_back("eos");
                      modules.push_back("crksph-hydro");
                      modules.push_back("kinematics");
                      return modules;
                    });
  catalog.addModule("crksph-hydro", "CRKSPH: linear RK kernel, antisymmetric pair forces",
                    ModuleFactory::of<CrkHydro>());
  catalog.addModule("pecm-hydro", "PECM mass, momentum and energy equations (paper section 3)",
                    ModuleFactory::of<PecmHydro>());
  catalog.addModule("rkpm-hydro", "SPH equations with reproducing-kernel gradients (RKPM)",
                    ModuleFactory::of<RkpmHydro>());
  catalog.addModule("cspm-hydro", "difference-form equations with CSPM gradients",
                    ModuleFactory::of<CspmHydro>());
  catalog.addModule("beam-deposition",
                    "energy a ray-beam deposits, Beer-Lambert dI/ds = -kappa_m rho I along rays",
                    ModuleFactory::of<BeamDeposition>());
  catalog.addModule("program-burn",
                    "an explosive's detonation: program burn at speed D, its particles moved to "
                    "the products matter, the chemical energy released over the burn width",
                    ModuleFactory::of<ProgramBurn>());
  catalog.addModule("heat-conduction",
                    "Fourier conduction, Cleary & Monaghan's SPH form; implicit (IMEX) or explicit "
                    "([[module]] type = \"heat-conduction\")",
                    ModuleFactory::of<HeatConduction>());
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
