// The parts of a Simulation that a scene adds beyond its particles: the boundaries, the modules
// of the method, of the matters (sources) and of the [[module]] tables, and the module graph.
#include <algorithm>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

template <int D>
void Simulation<D>::buildBoundaries() {
  const std::string where = scene_.document->file().string() + ": boundary.";
  for (int a = 0; a < D; ++a) {
    const auto& kinds = scene_.boundary[a];
    if ((kinds[0] == "periodic") != (kinds[1] == "periodic")) {
      throw InputError(where + kAxes[a] +
                       ": periodic must be set on both faces of an axis (got [\"" + kinds[0] +
                       "\", \"" + kinds[1] + "\"])");
    }
    for (int side = 0; side < 2; ++side) {
      if (side == 1 && kinds[1] == "periodic") break;  // one object handles the axis
      const auto& entry = catalog_.boundaries().at(kinds[side], where + kAxes[a]);
      BoundarySetup<D> setup{scene_, a, side, domain_};
      boundaries_.push_back(entry.create.template get<D>()(setup));
    }
  }
}

template <int D>
void Simulation<D>::buildModules() {
  MethodRequirements req;
  for (const auto* m : matterView_) {
    req.viscosity |= m->factors().viscosityOn();
    req.heatFlux |= m->factors().heatFluxOn();
    req.velocityAdjustment |= m->factors().velocityAdjustmentOn();
  }
  const SceneNode disc = scene_.root.table("discretization");
  const MethodNeeds needs = catalog_.methodNeeds(scene_.method);
  req.densitySummation = disc.choice("density", needs.densitySummation ? "summation" : "continuity",
                                     {"continuity", "summation"}) == "summation";
  if (needs.densitySummation && !req.densitySummation) {
    disc.fail("density", "method '" + scene_.method +
                             "' sums the density with each particle's own h: it takes "
                             "\"summation\" (or the key left out)");
  }
  densitySummation_ = req.densitySummation;
  // Under summation the initial state keeps the scene's specific energy ("energy"), or its
  // pressure ("pressure": e_i from p and the summed density, so that the first pressure field
  // is the scene's; grad-h SPH's default), or its density and energy ("mass": each mass scaled
  // so that the summed density is the scene's; gsph's default).
  const std::string start =
      disc.choice("summation_start", needs.densitySummation ? needs.summationStart : "energy",
                  {"energy", "pressure", "mass"});
  // A scene that every method runs (pecm compare) may set it for the members that sum: it is a
  // contradiction only beside an explicit density = "continuity".
  if (disc.has("summation_start") && !densitySummation_ && disc.has("density")) {
    disc.fail("summation_start",
              "applies to density = \"summation\" only (the scene sets "
              "density = \"continuity\")");
  }
  pressureStart_ = densitySummation_ && start == "pressure";
  massStart_ = densitySummation_ && start == "mass";
  const SceneNode run = scene_.root.table("run");
  const auto& method =
      catalog_.methods().at(scene_.method, run.location("method") + ": run.method");
  RunSetup<D> setup{scene_, matterView_, kernel_, req};
  setup.fields = &catalog_.fields();
  setup.dx = scene_.dx;
  setup.initialX = distributed_ ? wholeInitialX_.data() : initialX_.data();
  setup.initialMatter = distributed_ ? wholeMatter_.data() : cloud_.matter.data();
  setup.particles = globalParticles_;
  setup.method = scene_.method;
  // Option tables of the other methods ([sph], [rkpm], ...) configure them in comparisons
  // (pecm compare, --method): their keys and values are checked here by building those
  // methods' modules, which are then dropped.
  for (const auto* entry : catalog_.methods().entries()) {
    if (entry->name == scene_.method || !scene_.root.has(entry->name)) continue;
    RunSetup<D> its = setup;
    its.method = entry->name;
    for (const std::string& name : entry->create(req)) {
      const auto& other = catalog_.modules().at(name, "method '" + entry->name + "'");
      other.create.template get<D>()(its);
    }
  }
  std::vector<std::unique_ptr<PhysicsModule<D>>> modules;
  for (const std::string& name : method.create(req)) {
    const auto& entry = catalog_.modules().at(name, "method '" + scene_.method + "'");
    modules.push_back(entry.create.template get<D>()(setup));
  }
  // The exact Riemann, Noh and Sedov solutions know no sources and no added modules.
  auto dropExactSolutions = [&](const std::string& what) {
    if (riemann_ || radial_) {
      exactFailure_ = what + " adds to the flow, which no exact solution of the program includes";
    }
    riemann_.reset();
    radial_.reset();
  };
  // Matters that act beyond the method's equations do so through their source modules (a beam
  // through its deposition, an explosive through its burn).
  for (const auto& matter : matters_) {
    if (matter->sourceModules().empty()) continue;
    RunSetup<D> sourceSetup = setup;
    sourceSetup.source = matter.get();
    dropExactSolutions("the " + matter->className() + " '" + matter->name() + "'");
    for (const std::string& name : matter->sourceModules()) {
      const auto& entry = catalog_.modules().at(name, "matter '" + matter->name() + "'");
      modules.push_back(entry.create.template get<D>()(sourceSetup));
    }
  }
  // Modules the scene names in [[module]] tables, after those of the method and the matters.
  for (const SceneNode& node : scene_.modules) {
    const std::string type = node.string("type");
    const auto& entry =
        catalog_.modules().at(type, node.location("type") + ": " + node.keyPath("type"));
    for (const auto& m : modules) {
      if (m->name() == type) {
        node.fail("type", "module '" + type + "' is already part of the run (method '" +
                              scene_.method + "' or a matter names it)");
      }
    }
    RunSetup<D> moduleSetup = setup;
    moduleSetup.options = &node;
    dropExactSolutions("module '" + type + "'");
    modules.push_back(entry.create.template get<D>()(moduleSetup));
  }
  scheduler_ = std::make_unique<Scheduler<D>>(std::move(modules));
  if (scheduler_->written().contains(Field::ExternalEnergy)) {
    // The external-energy account: one more integrated scalar, zero at t = 0.
    cloud_.layout.extra = 1;
    cloud_.state.resize(cloud_.layout.size(), 0.0);
    scratchRates_.resize(cloud_.layout.size(), 0.0);
  }
  const FieldRegistry& fields = catalog_.fields();
  derived_.assign(static_cast<std::size_t>(fields.count()), {});
  const FieldSet written = scheduler_->written();
  for (int k = 0; k < fields.count(); ++k) {
    if (FieldRegistry::isDerived(Field(k)) && written.contains(Field(k))) {
      derived_[static_cast<std::size_t>(k)].resize(cloud_.size());
    }
  }
}

template <int D>
std::string Simulation<D>::explain() const {
  std::string s = "module graph of " + scene_.document->file().string() + " (method " +
                  scene_.method + ", D = " + std::to_string(D) + "), in evaluation order:\n" +
                  scheduler_->explain(catalog_.fields());
  const NeighbourNumber ngb = neighbourNumber(D, support_, scene_.hOverDx);
  std::ostringstream res;
  res.precision(4);
  res << "  resolution: eta = h_over_dx = " << scene_.hOverDx
      << (scene_.hOverDxDefault
              ? " (the default of " + scene_.method + " in " + std::to_string(D) + "D)"
              : std::string())
      << " (" << (variableH_ ? "h = eta (m/rho)^(1/D)" : "h = eta dx") << "), support " << support_
      << " h: " << ngb.lattice << " neighbours on a cubic lattice (" << ngb.continuum
      << " in the continuum)\n";
  s += res.str();
  s += "  integrated state per particle: position, velocity, density, energy";
  if (cloud_.layout.extra) s += "; and the external-energy account";
  s += "\n  time integration: ";
  if (scene_.integrator.type == "leapfrog") {
    s += "leapfrog (kick-drift-kick, one right-hand side per step)\n";
  } else if (scene_.integrator.type == "leapfrog-bins") {
    s += "leapfrog-bins (kick-drift-kick, each particle on its own power-of-two step, "
         "neighbours' steps within 4x)\n";
  } else if (scheduler_->hasImplicit()) {
    s += "ARKStep IMEX, ARK3(2)4L[2]SA: the explicit modules in the explicit part, the implicit "
         "ones solved by Newton with matrix-free GMRES\n"
         "  cost: every GMRES iteration evaluates the implicit modules once; where the explicit "
         "step is not far below the hydrodynamic one, integration = \"explicit\" is faster "
         "(docs/multiphysics.md, \"Implicit or explicit\")\n";
  } else {
    s += "ERKStep, table " + scene_.integrator.table + " (no implicit module)\n";
  }
  return s;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
