#include "framework/run/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/Errors.hpp"
#include "framework/core/VirtualMatter.hpp"
#include "framework/run/Parallel.hpp"
#include "framework/time/ArkodeIntegrator.hpp"

namespace pecm {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

template <int D>
Simulation<D>::Simulation(const Scene& scene, const Catalog& catalog)
    : scene_(scene), catalog_(catalog) {
  if (scene.dimension != D) throw std::logic_error("Simulation dimension mismatch");
  makeKernel(scene.kernel, kernel_);
  buildMatters();
  try {
    bool confined = true;  // walls or periodic faces across the flow keep it planar
    for (int a = 1; a < D; ++a) {
      for (const std::string& kind : scene.boundary[a]) {
        confined &= kind == "wall" || kind == "periodic";
      }
    }
    riemann_ = RiemannProblem::of(matterView_, D, confined);
  } catch (const std::exception& e) {
    exactFailure_ = e.what();  // the run goes on without errors against an exact solution
  }
  if (scene.metricsWindow && riemann_ &&
      !riemann_->restrictTo((*scene.metricsWindow)[0], (*scene.metricsWindow)[1])) {
    scene.root.table("metrics").fail(
        "window", "must lie inside the initial domain [" + std::to_string(riemann_->lo()) + ", " +
                      std::to_string(riemann_->hi()) +
                      "] and contain the interface x = " + std::to_string(riemann_->interface()));
  }
  buildBoundaries();
  findRadialProblem();
  buildParticles();
  initialX_.assign(cloud_.x(), cloud_.x() + D * cloud_.size());
  if (D > 1 && matterView_.size() > 1 && !riemann_) {
    interfaceGaps_ =
        InterfaceGapTracker(cloud_.x(), cloud_.matter.data(), cloud_.size(), D, scene_.dx);
  }
  buildModules();
  scene.document->checkUnknownKeys();
}

template <int D>
Simulation<D>::~Simulation() = default;

template <int D>
void Simulation<D>::buildMatters() {
  for (const SceneNode& node : scene_.matters) {
    const std::string cls = node.string("class");
    const auto& entry =
        catalog_.matterClasses().at(cls, node.location("class") + ": " + node.keyPath("class"));
    BuildContext context{catalog_, D, 0.0};
    auto matter = entry.create(node, context);
    for (const auto& other : matters_) {
      if (other->name() == matter->name()) {
        node.fail("name", "two matters are called '" + matter->name() + "'");
      }
    }
    matters_.push_back(std::move(matter));
  }
  // Ids: the substantial matters 0 .. S-1 in scene order (they index per-matter tables and
  // the particles' matter field), then the virtual ones.
  int id = 0;
  for (const auto& m : matters_) {
    if (m->isSubstantial()) m->setId(id++);
  }
  for (const auto& m : matters_) {
    if (!m->isSubstantial()) m->setId(id++);
  }
  for (std::size_t k = 0; k < matters_.size(); ++k) {
    if (auto* s = dynamic_cast<const SubstantialMatter*>(matters_[k].get())) {
      matterView_.push_back(s);
      substantialNodes_.push_back(scene_.matters[k]);
    }
  }
  if (matterView_.empty()) {
    throw InputError(scene_.root.location() + ": the scene has no substantial matter");
  }
  for (std::size_t a = 0; a < matterView_.size(); ++a) {
    for (std::size_t b = a + 1; b < matterView_.size(); ++b) {
      if (matterView_[a]->isBox() && matterView_[b]->isBox() &&
          matterView_[a]->region().overlaps(matterView_[b]->region())) {
        const SceneNode& node = substantialNodes_[b];
        node.fail("region", "overlaps the region of matter '" + matterView_[a]->name() +
                                "'; regions may touch but not intersect");
      }
    }
  }
  domain_ = matterView_.front()->region();
  for (const auto* m : matterView_) {
    for (int a = 0; a < D; ++a) {
      domain_.lo[a] = std::min(domain_.lo[a], m->region().lo[a]);
      domain_.hi[a] = std::max(domain_.hi[a], m->region().hi[a]);
    }
  }
  checkForGaps();
}

template <int D>
void Simulation<D>::checkForGaps() const {
  // Regions that do not overlap fill their bounding box exactly when their volumes sum to its.
  const SceneNode disc = scene_.root.table("discretization");
  if (disc.boolean("allow_gaps", false)) return;
  // Only boxes are checked: a disc, a difference, ... may leave vacuum on purpose (a disc of gas
  // alone in its bounding box), so their scenes are not checked for gaps.
  for (const auto* m : matterView_) {
    if (!m->isBox()) return;
  }
  double covered = 0.0, box = 1.0;
  for (const auto* m : matterView_) {
    double volume = 1.0;
    for (int a = 0; a < D; ++a) volume *= m->region().length(a);
    covered += volume;
  }
  for (int a = 0; a < D; ++a) box *= domain_.length(a);
  if (covered >= box * (1.0 - 1e-9)) return;
  std::ostringstream s;
  s.precision(6);
  std::size_t after = 0;
  if (D == 1) {  // name the gap: the first matter whose region starts right of all before it
    std::vector<std::size_t> order(matterView_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return matterView_[a]->region().lo[0] < matterView_[b]->region().lo[0];
    });
    double reach = matterView_[order[0]]->region().hi[0];
    for (std::size_t k = 1; k < order.size(); ++k) {
      const Region& r = matterView_[order[k]]->region();
      if (r.lo[0] > reach + 1e-12 * domain_.length(0)) {
        after = order[k];
        s << "leaves a gap [" << reach << ", " << r.lo[0] << "] m before it";
        break;
      }
      reach = std::max(reach, r.hi[0]);
    }
  } else {
    s << "and the others cover " << covered / box
      << " of their bounding box: the regions leave gaps";
  }
  substantialNodes_[after].fail("region",
                                s.str() +
                                    "; make the regions touch, or set "
                                    "discretization.allow_gaps = true for vacuum between matters");
}

template <int D>
void Simulation<D>::findRadialProblem() {
  std::vector<MirrorPlane> mirrors;
  for (int a = 0; a < D; ++a) {
    for (int side = 0; side < 2; ++side) {
      if (scene_.boundary[a][side] == "wall") {
        mirrors.push_back({a, side == 0 ? domain_.lo[a] : domain_.hi[a]});
      }
    }
  }
  // Noh's margin: two kernel radii at the initial smoothing length.
  const double margin = 2.0 * kernelSupport(kernel_) * scene_.hOverDx * scene_.dx;
  if (!riemann_) radial_ = RadialProblem::of(matterView_, D, mirrors, scene_.dx, margin);
  if (scene_.metricsRadius > 0.0) {
    if (!radial_) {
      scene_.root.table("metrics").fail(
          "radius",
          "is for radial problems (Noh: one gamma-law matter with an inward radial "
          "velocity; Sedov: one at rest with a hot spot), and this scene is none");
    }
    radial_->setMeasureRadius(scene_.metricsRadius);
  }
}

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
  req.densitySummation =
      disc.choice("density", "continuity", {"continuity", "summation"}) == "summation";
  densitySummation_ = req.densitySummation;
  const SceneNode run = scene_.root.table("run");
  const auto& method =
      catalog_.methods().at(scene_.method, run.location("method") + ": run.method");
  RunSetup<D> setup{scene_, catalog_, matterView_, kernel_, req};
  setup.dx = scene_.dx;
  // Option tables of the other methods ([sph], [rkpm], ...) configure them in comparisons
  // (pecm compare, --method): their keys and values are checked here by building those
  // methods' modules, which are then dropped.
  for (const auto* entry : catalog_.methods().entries()) {
    if (entry->name == scene_.method || !scene_.root.has(entry->name)) continue;
    for (const std::string& name : entry->create(req)) {
      const auto& other = catalog_.modules().at(name, "method '" + entry->name + "'");
      other.create.template get<D>()(setup);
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
  // Virtual matters act through their source modules (a beam through its deposition).
  for (const auto& matter : matters_) {
    const auto* virtualMatter = dynamic_cast<const VirtualMatter*>(matter.get());
    if (!virtualMatter) continue;
    RunSetup<D> sourceSetup = setup;
    sourceSetup.source = virtualMatter;
    dropExactSolutions("the " + virtualMatter->className() + " '" + virtualMatter->name() + "'");
    for (const std::string& name : virtualMatter->sourceModules()) {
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
  derived_.assign(static_cast<int>(Field::Count), {});
  const FieldSet written = scheduler_->written();
  for (Field f : {Field::VelocityDivergence}) {
    if (written.contains(f)) derived_[static_cast<int>(f)].resize(cloud_.size());
  }
}

template <int D>
void Simulation<D>::rebuildNeighbors(const double* x, const double* v, const double* rho,
                                     const double* e) {
  const std::size_t n = cloud_.size();
  auto& ghosts = cloud_.ghosts;
  ghosts.clear();
  ghosts.update(x, v, rho, e, n);
  for (const auto& b : boundaries_) {
    b->makeGhosts(x, n, (1.0 + skinFactor_) * range_, ghosts);
    ghosts.update(x, v, rho, e, n);
  }
  const std::size_t all = n + ghosts.size();
  cloud_.m.resize(all);
  cloud_.h.resize(all);
  cloud_.matter.resize(all);
  cloud_.p.resize(all);
  cloud_.c.resize(all);
  ghosts.copyToGhosts(cloud_.m.data(), n);
  ghosts.copyToGhosts(cloud_.h.data(), n);
  ghosts.copyToGhosts(cloud_.matter.data(), n);
  for (auto& f : derived_) {
    if (!f.empty()) f.resize(all);
  }
  radius_.resize(all);
  for (std::size_t k = 0; k < all; ++k) radius_[k] = support_ * cloud_.h[k];
  neighbors_.build({ghosts.xAll(), D * all}, n, radius_, skinFactor_);
}

template <int D>
void Simulation<D>::updateSmoothingLengths(const double* rho) {
  const std::size_t n = cloud_.size();
  parallelFor(n, [&](std::size_t i) {
    // A non-physical density keeps the last h; the EOS module's guard stops the run.
    if (rho[i] > 0.0 && std::isfinite(rho[i])) {
      const double volume = cloud_.m[i] / rho[i];
      // sqrt is pow(V, 1/2) correctly rounded, as glibc's pow is, and 10x faster.
      const double width = D == 1 ? volume : D == 2 ? std::sqrt(volume) : std::pow(volume, 1.0 / D);
      cloud_.h[i] = std::min(hCap_, scene_.hOverDx * width);
    }
  });
  range_ = support_ * parallelMax(n, 0.0, [&](std::size_t i) { return cloud_.h[i]; });
}

template <int D>
void Simulation<D>::prepareStage(double t, const double* y) {
  const auto& L = cloud_.layout;
  const std::size_t n = L.n;
  // Under summation h is set once per step (beginStep), from the density summed at its start.
  if (variableH_ && !densitySummation_) updateSmoothingLengths(L.rho(y));
  if (variableH_) {
    parallelBlocks(n, [&](std::size_t b, std::size_t end) {
      for (std::size_t i = b; i < end; ++i) radius_[i] = support_ * cloud_.h[i];
    });
  }
  if (neighbors_.needsRebuild({L.x(y), D * n}, n, {radius_.data(), n})) {
    rebuildNeighbors(L.x(y), L.v(y), L.rho(y), L.e(y));
  } else {
    cloud_.ghosts.update(L.x(y), L.v(y), L.rho(y), L.e(y), n);
    if (variableH_) cloud_.ghosts.copyToGhosts(cloud_.h.data(), n);
  }
  cloud_.ghosts.updateVolumes(cloud_.m.data());
  StageContext<D>& s = stage_;
  s.t = t;
  s.n = n;
  s.nAll = n + cloud_.ghosts.size();
  s.x = L.x(y);
  s.v = L.v(y);
  s.rho = L.rho(y);
  s.e = L.e(y);
  s.ghosts = &cloud_.ghosts;
  s.m = cloud_.m.data();
  s.h = cloud_.h.data();
  s.matter = cloud_.matter.data();
  s.p = cloud_.p.data();
  s.c = cloud_.c.data();
  for (int f = 0; f < static_cast<int>(Field::Count); ++f) {
    s.derived[f] = derived_[f].empty() ? nullptr : derived_[f].data();
  }
  s.neighbors = &neighbors_;
  s.kernel = kernel_;
}

template <int D>
void Simulation<D>::bindRates(double* ydot) {
  const auto& L = cloud_.layout;
  parallelBlocks(L.size(),
                 [&](std::size_t b, std::size_t end) { std::fill(ydot + b, ydot + end, 0.0); });
  stage_.dx = L.x(ydot);
  stage_.dv = L.v(ydot);
  stage_.drho = L.rho(ydot);
  stage_.de = L.e(ydot);
  stage_.dExternal = L.external(ydot);
}

template <int D>
void Simulation<D>::rhs(double t, const double* y, double* ydot) {
  prepareStage(t, y);
  bindRates(ydot);
  scheduler_->evaluate(stage_, TimePart::Explicit);
  haveRates_ = true;
}

template <int D>
void Simulation<D>::rhsImplicit(double t, const double* y, double* ydot) {
  // The explicit rates stay what the step limits and messages read (stage_'s rate pointers).
  const StageContext<D> kept = stage_;
  prepareStage(t, y);
  if (densitySummation_) scheduler_->evaluateWriters(FieldSet{Field::Density}, stage_);
  bindRates(ydot);
  scheduler_->evaluate(stage_, TimePart::Implicit);
  stage_.dx = kept.dx;
  stage_.dv = kept.dv;
  stage_.drho = kept.drho;
  stage_.de = kept.de;
  stage_.dExternal = kept.dExternal;
}

template <int D>
std::string Simulation<D>::explain() const {
  std::string s = "module graph of " + scene_.document->file().string() + " (method " +
                  scene_.method + ", D = " + std::to_string(D) + "), in evaluation order:\n" +
                  scheduler_->explain();
  s += "  integrated state per particle: position, velocity, density, energy";
  if (cloud_.layout.extra) s += "; and the external-energy account";
  s += "\n  time integration: ";
  if (scheduler_->hasImplicit()) {
    s += "ARKStep IMEX, ARK3(2)4L[2]SA: the explicit modules in the explicit part, the implicit "
         "ones solved by Newton with matrix-free GMRES\n";
  } else {
    s += "ERKStep, table " + scene_.integrator.table + " (no implicit module)\n";
  }
  return s;
}

template <int D>
double Simulation<D>::stableStep(double t, const double* y) {
  if (!haveRates_) rhs(t, y, scratchRates_.data());
  stepLimit_ = scheduler_->stableTimeStep();
  stepLimit_.offer(energyLimitedStep(y));
  return stepLimit_.dt;
}

template <int D>
StepLimit Simulation<D>::energyLimitedStep(const double* y) const {
  const auto& L = cloud_.layout;
  const double* e = L.e(y);
  const double* rho = densitySummation_ ? summedRho_.data() : L.rho(y);
  StepLimit limit;
  for (const auto* m : matterView_) {
    const Eos& eos = m->eos();
    const Index b = m->begin();
    limit.offer(parallelForLimit(
        static_cast<std::size_t>(m->end() - b), [&](std::size_t k, StepLimit& local) {
          const Index i = b + static_cast<Index>(k);
          const double de = stage_.de[i];
          if (de < 0.0) {
            const double margin = std::max(0.0, e[i] - eos.minimumEnergy(rho[i]));
            local.offer(0.5 * margin / -de, i, "energy positivity");
          }
        }));
  }
  return limit;
}

template <int D>
std::string Simulation<D>::describeStepLimit() const {
  std::ostringstream s;
  s.precision(6);
  s << "the step is set by the " << stepLimit_.reason << " limit";
  const Index i = stepLimit_.particle;
  if (i < 0 || i >= static_cast<Index>(cloud_.size())) return s.str();
  const auto* m = matterView_[static_cast<std::size_t>(cloud_.matter[i])];
  s << " of particle " << i << " of matter '" << m->name() << "' (x = " << cloud_.x()[D * i]
    << " m, rho = " << density()[i] << " kg/m^3, e = " << cloud_.e()[i]
    << " J/kg, de/dt = " << stage_.de[i] << " W/kg, drho/dt = " << stage_.drho[i] << " kg/m^3/s)";
  return s.str();
}

template <int D>
void Simulation<D>::updateSummedDensity(double t) {
  if (!densitySummation_) return;
  prepareStage(t, cloud_.state.data());
  scheduler_->evaluateWriters(FieldSet{Field::Density}, stage_);
  summedRho_.assign(stage_.rho, stage_.rho + cloud_.size());
}

template <int D>
void Simulation<D>::beginStep() {
  if (variableH_ && densitySummation_) updateSmoothingLengths(summedRho_.data());
}

template <int D>
const double* Simulation<D>::density() const {
  return densitySummation_ ? summedRho_.data() : cloud_.rho();
}

template <int D>
void Simulation<D>::updateDerived() {
  prepareStage(stage_.t, cloud_.state.data());
  for (const auto* m : matterView_) {
    const std::size_t b = static_cast<std::size_t>(m->begin());
    const std::size_t len = static_cast<std::size_t>(m->end() - m->begin());
    m->updateState({density() + b, len}, {cloud_.e() + b, len}, {cloud_.p.data() + b, len},
                   {cloud_.c.data() + b, len});
  }
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
