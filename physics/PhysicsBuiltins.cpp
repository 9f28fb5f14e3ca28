#include "physics/PhysicsBuiltins.hpp"

#include "framework/catalog/EosModule.hpp"

#include "physics/beam/BeamDeposition.hpp"
#include "physics/boundaries/BufferBoundary.hpp"
#include "physics/boundaries/MirrorBoundaries.hpp"
#include "physics/burn/ProgramBurn.hpp"
#include "physics/common/DensitySummation.hpp"
#include "physics/common/VelocityDivergence.hpp"
#include "physics/conduction/HeatConduction.hpp"
#include "physics/crksph/CrkHydro.hpp"
#include "physics/cspm/CspmHydro.hpp"
#include "physics/gradh/GradhDensity.hpp"
#include "physics/gradh/GradhHydro.hpp"
#include "physics/gsph/GsphHydro.hpp"
#include "physics/msph/MsphHydro.hpp"
#include "physics/pecm/PecmHydro.hpp"
#include "physics/rkpm/RkpmHydro.hpp"
#include "physics/sph/SphHydro.hpp"

namespace pecm {

namespace {

// The grad-h solve weighted by number (gsph-density).
template <int D>
std::unique_ptr<PhysicsModule<D>> numberDensity(const RunSetup<D>& setup) {
  return std::make_unique<GradhDensity<D>>(setup, GradhDensity<D>::Weights::Number);
}

}  // namespace

void registerBuiltinPhysics(Catalog& catalog) {
  addPhysicsKeys(catalog.keys());
  // The SPH family: the same module list around each method's hydro module.
  auto sphFamily = [](const char* hydro) {
    return [hydro](const MethodRequirements& req) {
      std::vector<std::string> modules;
      if (req.densitySummation) modules.push_back(DensitySummation<1>::kName);
      modules.push_back(EosModule<1>::kName);
      if (req.heatFlux) modules.push_back(VelocityDivergence<1>::kName);
      modules.push_back(hydro);
      modules.push_back(KinematicsModule<1>::kName);
      return modules;
    };
  };
  catalog.addMethod("sph", "standard SPH, the paper's eqs. (1)-(3), Monaghan viscosity, heat flux",
                    sphFamily(PlainSphHydro<1>::kName));
  catalog.addMethod("rkpm",
                    "difference-form SPH equations with the reproducing-kernel gradient of order "
                    "n_c ([rkpm] order)",
                    sphFamily(RkpmHydro<1>::kName));
  catalog.addMethod("cspm", "difference-form equations with CSPM's corrected first derivative",
                    sphFamily(CspmHydro<1>::kName));
  catalog.addModule<PlainSphHydro>("SPH mass, momentum and energy equations (paper eqs. 1-3)");
  catalog.addMethod(
      "msph",
      "difference-form SPH equations with MSPH's gradient (simultaneous f, grad f, Hessian)",
      sphFamily(MsphHydro<1>::kName));
  catalog.addModule<MsphHydro>("SPH equations with MSPH gradients");
  catalog.addMethod("pecm",
                    "PECM (Ma & Zhao 2017), its compatible reading: mass-weighted momentum "
                    "kernel with antisymmetric pair forces, compatible energy, Pi, H in "
                    "convergence, Phi on approach ([pecm] reading)",
                    sphFamily(PecmHydro<1>::kName));
  catalog.addMethod("pecm-literal",
                    "PECM as printed (Ma & Zhao 2017): mass-weighted momentum kernel, p_j, "
                    "modularizing factors Pi, H, Phi (pecm with reading = \"literal\")",
                    sphFamily(PecmHydro<1>::kName));
  catalog.addMethod("pecm-consistent",
                    "PECM with p_j - p_i in the momentum equation (keeps a pressure "
                    "equilibrium at rest)",
                    sphFamily(PecmHydro<1>::kName));
  catalog.addMethod("crksph", "conservative reproducing-kernel SPH (Frontiere, Raskin & Owen 2017)",
                    [](const MethodRequirements& req) {
                      std::vector<std::string> modules;
                      if (req.densitySummation) modules.push_back(DensitySummation<1>::kName);
                      modules.push_back(EosModule<1>::kName);
                      modules.push_back(CrkHydro<1>::kName);
                      modules.push_back(KinematicsModule<1>::kName);
                      return modules;
                    });
  catalog.addModule<CrkHydro>("CRKSPH: linear RK kernel, antisymmetric pair forces");
  catalog.addField(GradhDensity<1>::kOmegaField,
                   "grad-h factor Omega_i = 1 - (dh/drho) sum_j m_j dW_ij/dh (sph-gradh)");
  catalog.addField(GradhDensity<1>::kCurlField, "|curl v| with each particle's own h (sph-gradh)");
  catalog.addMethod(
      "sph-gradh",
      "grad-h SPH (Springel & Hernquist 2002, Price 2012): h solved with the summed density, "
      "signal-velocity viscosity, Balsara switch",
      [](const MethodRequirements&) {
        return std::vector<std::string>{GradhDensity<1>::kName, EosModule<1>::kName,
                                        GradhHydro<1>::kName, KinematicsModule<1>::kName};
      },
      MethodNeeds{.densitySummation = true, .variableH = true});
  catalog.addModule<GradhDensity>(
      "grad-h SPH density: rho_i h_i^D = m_i eta^D solved with rho_i = sum_j m_j W(r_ij, h_i)");
  catalog.addModule<GradhHydro>("grad-h SPH momentum and energy equations (sph-gradh)");
  catalog.addMethod(
      "gsph",
      "Godunov SPH (Inutsuka 2002, Cha & Whitworth 2003): a Riemann problem per pair on "
      "slope-limited states, number-density volumes, no artificial viscosity",
      [](const MethodRequirements&) {
        return std::vector<std::string>{GradhDensity<1>::kNumberName, EosModule<1>::kName,
                                        GsphHydro<1>::kName, KinematicsModule<1>::kName};
      },
      MethodNeeds{.densitySummation = true, .variableH = true, .summationStart = "mass"});
  catalog.addModule(GradhDensity<1>::kNumberName,
                    "number density n_i = sum_j W(r_ij, h_i) with n_i h_i^D = eta^D solved, "
                    "rho_i = m_i n_i (gsph)",
                    ModuleFactory{numberDensity<1>, numberDensity<2>, numberDensity<3>});
  catalog.addModule<GsphHydro>("Godunov SPH momentum and energy equations (gsph)");
  catalog.addModule<PecmHydro>("PECM mass, momentum and energy equations (paper section 3)");
  catalog.addModule<RkpmHydro>("SPH equations with reproducing-kernel gradients (RKPM)");
  catalog.addModule<CspmHydro>("difference-form equations with CSPM gradients");
  catalog.addModule<BeamDeposition>(
      "energy a ray-beam deposits, Beer-Lambert dI/ds = -kappa_m rho I along rays");
  catalog.addModule<ProgramBurn>(
      "an explosive's detonation: program burn at speed D, its particles moved to "
      "the products matter, the chemical energy released over the burn width");
  catalog.addModule<HeatConduction>(
      "Fourier conduction, Cleary & Monaghan's SPH form; implicit (IMEX) or explicit "
      "([[module]] type = \"heat-conduction\")");
  catalog.addModule<DensitySummation>("SPH density by summation, rho_i = sum_j m_j W_ij");
  catalog.addModule<VelocityDivergence>("SPH estimate of div v (for the heat flux)");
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
