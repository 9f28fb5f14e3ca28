#include "framework/run/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/run/Collective.hpp"
#include "framework/run/Decomposition.hpp"
#include "framework/time/ArkodeIntegrator.hpp"
#include "framework/time/ButcherTables.hpp"

namespace pecm {

template <int D>
Simulation<D>::Simulation(const Scene& scene, const Catalog& catalog)
    : scene_(scene), catalog_(catalog) {
  if (scene.dimension != D) throw std::logic_error("Simulation dimension mismatch");
  checkButcherTable(scene.integrator.table, scene.integrator.tableWhere);
  checkCfl(scene.integrator);
  makeKernel(scene.kernel, kernel_);
  neighbors_.setOnDemand(true);  // prepareStage gathers the lists each stage needs
  buildMatters();
  if (emptyMatter_) {
    exactFailure_ = "matter '" + emptyMatter_->name() +
                    "' starts empty and receives particles by mass transfer, which no exact "
                    "solution of the program includes";
  } else {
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
  distribute();
  buildModules();
  const std::string& type = scene.integrator.type;
  if (type.starts_with("leapfrog") && scheduler_->hasImplicit()) {
    throw InputError(scene.integrator.typeWhere + ": \"" + type +
                     "\" is explicit and this scene has an implicit module (heat "
                     "conduction); use type = \"arkode_erk\", which solves it by IMEX");
  }
  if (type == "leapfrog-bins") {
    std::string names;
    for (const auto& m : scheduler_->withoutSubsets()) names += (names.empty() ? "" : ", ") + m;
    if (!names.empty()) {
      throw InputError(scene.integrator.typeWhere + ": \"leapfrog-bins\" steps particles " +
                       "individually, which modules " + names + " of method '" + scene.method +
                       "' do not support (methods that do: sph-gradh); use \"leapfrog\"");
    }
    if (cloud_.layout.extra) {
      throw InputError(scene.integrator.typeWhere +
                       ": \"leapfrog-bins\" does not integrate the external-energy account of "
                       "this scene's energy sources; use \"leapfrog\"");
    }
  }
  scene.document->checkUnknownKeys();
  // A solid is read and checked whole, then refused: no method carries its deviatoric stress
  // yet (docs/solids.md, "Not built yet").
  for (std::size_t k = 0; k < matterView_.size(); ++k) {
    if (!matterView_[k]->strength()) continue;
    substantialNodes_[k].fail(
        "class", "matter '" + matterView_[k]->name() +
                     "' is a solid, whose deviatoric stress no method carries yet "
                     "(docs/solids.md); class \"fluid\" with the same EOS is its hydrodynamic "
                     "limit");
  }
}

template <int D>
Simulation<D>::~Simulation() = default;

template <int D>
void Simulation<D>::buildMatters() {
  for (const SceneNode& node : scene_.matters) {
    const std::string cls = node.string("class");
    const auto& entry =
        catalog_.matterClasses().at(cls, node.location("class") + ": " + node.keyPath("class"));
    const BuildContext context = buildContext(catalog_, D);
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
      if (matterView_[a]->startsEmpty() || matterView_[b]->startsEmpty()) continue;
      if (matterView_[a]->isBox() && matterView_[b]->isBox() &&
          matterView_[a]->region().overlaps(matterView_[b]->region())) {
        const SceneNode& node = substantialNodes_[b];
        node.fail("region", "overlaps the region of matter '" + matterView_[a]->name() +
                                "'; regions may touch but not intersect");
      }
    }
  }
  const SubstantialMatter* first = nullptr;
  for (const auto* m : matterView_) {
    if (!m->startsEmpty() && !first) first = m;
    if (m->startsEmpty() && !emptyMatter_) emptyMatter_ = m;
  }
  if (!first) {
    throw InputError(scene_.root.location() +
                     ": every substantial matter is without region; at least one needs a region "
                     "to hold particles at t = 0");
  }
  domain_ = first->region();
  for (const auto* m : matterView_) {
    if (m->startsEmpty()) continue;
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
    if (m->startsEmpty()) continue;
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
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < matterView_.size(); ++k) {
      if (!matterView_[k]->startsEmpty()) order.push_back(k);
    }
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
  // A matter that starts empty: no exact solution (see the constructor).
  if (!riemann_ && !emptyMatter_) {
    radial_ = RadialProblem::of(matterView_, D, mirrors, scene_.dx, margin);
  }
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
void Simulation<D>::rebuildNeighbors(const double* x, const double* v, const double* rho,
                                     const double* e) {
  const std::size_t n = cloud_.size();
  auto& ghosts = cloud_.ghosts;
  ghosts.clear();
  const double reach = (1.0 + skinFactor_) * range_;
  if (distributed_) {
    // The other ranks' particles within reach, shifted ghosts made of them on periodic axes.
    std::array<double, 3> period{0.0, 0.0, 0.0};
    for (int a = 0; a < D; ++a) {
      if (scene_.boundary[a][0] == "periodic") period[a] = domain_.length(a);
    }
    std::vector<double> extended(n);
    for (std::size_t i = 0; i < n; ++i) extended[i] = (1.0 + skinFactor_) * support_ * cloud_.h[i];
    halo_.select(x, n, D, extended.data(), period.data(), serial_.data());
    ghosts.setRemote(&halo_);
  }
  ghosts.update(x, v, rho, e, n);
  std::vector<std::size_t> firstImage{ghosts.size()};
  for (const auto& b : boundaries_) {
    b->makeGhosts(x, n, reach, ghosts);
    ghosts.update(x, v, rho, e, n);
    firstImage.push_back(ghosts.size());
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
  if (distributed_) {
    makeOrderKeys(firstImage);
    neighbors_.setOrderKeys(&orderKeys_);
  }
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
  range_ = support_ * Communicator::world().max(
                          parallelMax(n, 0.0, [&](std::size_t i) { return cloud_.h[i]; }));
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
  // A summation that solves h finds each stage's h from the lists (bounded by their reach,
  // GradhDensity): a quarter of the skin over D is kept for its growth within a step, h
  // changing as rho^(-1/D) (in 1D without it 154 of sod-1d's 82350 solves at n_left = 200 on
  // SSP-RK3 were bounded, with it 4; in 3D Sedov's octant a quarter of the whole skin took 74
  // builds, a twelfth 66, none bounded; docs/decisions.md). A plain summation keeps h through
  // the step and needs no reserve.
  const double growth = summationSolvesH_ ? 0.25 * skinFactor_ / D : 0.0;
  // A distributed run rebuilds on every rank when one needs it, from the largest displacement
  // of all (its remote ghosts move with their owners).
  const Communicator& comm = Communicator::world();
  const bool built = neighbors_.buildCount() > 0 && neighbors_.ownerCount() == n;
  const double elsewhere =
      distributed_ ? comm.max(built ? neighbors_.largestDisplacement({L.x(y), D * n}, n) : 0.0)
                   : 0.0;
  if (comm.any(
          neighbors_.needsRebuild({L.x(y), D * n}, n, {radius_.data(), n}, growth, elsewhere))) {
    rebuildNeighbors(L.x(y), L.v(y), L.rho(y), L.e(y));
  } else {
    cloud_.ghosts.update(L.x(y), L.v(y), L.rho(y), L.e(y), n);
    if (variableH_) cloud_.ghosts.copyToGhosts(cloud_.h.data(), n);
  }
  // The lists are gathered for the owners whose rates are wanted (all but under individual
  // time steps), from the last build's state: the same lists however many are gathered.
  if (!stage_.subset) {
    neighbors_.gatherAll();
  } else {
    neighbors_.gather(stage_.active);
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
  s.id = cloud_.id.data();
  s.m = cloud_.m.data();
  s.h = cloud_.h.data();
  s.matter = cloud_.matter.data();
  s.p = cloud_.p.data();
  s.c = cloud_.c.data();
  s.derived.fill(nullptr);
  for (std::size_t f = 0; f < derived_.size(); ++f) {
    if (!derived_[f].empty()) s.derived[f] = derived_[f].data();
  }
  s.neighbors = &neighbors_;
  s.kernel = kernel_;
}

template <int D>
StageContext<D> Simulation<D>::stateView(double t, const double* y) const {
  const auto& L = cloud_.layout;
  StageContext<D> s;
  s.t = t;
  s.n = L.n;
  s.x = L.x(y);
  s.v = L.v(y);
  s.rho = L.rho(y);
  s.e = L.e(y);
  return s;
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
  if (densitySummation_) {
    const double* x = cloud_.layout.x(y);
    rhsSummation_.x.assign(x, x + D * cloud_.size());
    rhsSummation_.hStart = cloud_.h;
    rhsSummation_.rho = stage_.rho;
    rhsSummation_.h = stage_.h;
    rhsSummation_.valid = true;
  }
}

template <int D>
void Simulation<D>::rhsImplicit(double t, const double* y, double* ydot) {
  // The explicit rates stay what the step limits and messages read (stage_'s rate pointers).
  const StageContext<D> kept = stage_;
  rhsSummation_.valid = false;  // its summation overwrites the explicit one's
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
double Simulation<D>::stableStep(double t, const double* y) {
  localStableStep(t, y);
  return reduceStableStep();
}

template <int D>
void Simulation<D>::localStableStep(double t, const double* y) {
  if (!haveRates_) rhs(t, y, scratchRates_.data());
  stepLimit_ = scheduler_->stableTimeStep();
  stepLimit_.offer(energyLimitedStep(y));
}

template <int D>
double Simulation<D>::reduceStableStep() {
  if (!distributed_) return stepLimit_.dt;
  // The smallest of all ranks (a step that is not finite or positive anywhere is so here).
  const Communicator& comm = Communicator::world();
  const bool bad = !(stepLimit_.dt > 0.0 && std::isfinite(stepLimit_.dt));
  const double global =
      comm.any(bad) ? (bad ? stepLimit_.dt : std::nan("")) : comm.min(stepLimit_.dt);
  if (!(stepLimit_.dt == global || bad)) stepLimit_ = StepLimit{global, -1, "another rank's"};
  stepLimit_.dt = global;
  return stepLimit_.dt;
}

template <int D>
StepLimit Simulation<D>::energyLimitedStep(const double* y) const {
  const auto& L = cloud_.layout;
  const double* e = L.e(y);
  const double* v = L.v(y);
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
            // At the bound (cold gas), the round-off band below it is the margin.
            double v2 = 0.0;
            for (int d = 0; d < D; ++d) v2 += v[D * i + d] * v[D * i + d];
            local.offer(energyPositivityStep(e[i], eos.minimumEnergy(rho[i]), v2, de), i,
                        "energy positivity");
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
  // A distributed run names the particle by its id (its index in the one-rank run).
  s << " of particle " << (distributed_ ? cloud_.id[i] : i) << " of matter '" << m->name()
    << "' (x = " << cloud_.x()[D * i] << " m, rho = " << density()[i]
    << " kg/m^3, e = " << cloud_.e()[i] << " J/kg, de/dt = " << stage_.de[i]
    << " W/kg, drho/dt = " << stage_.drho[i] << " kg/m^3/s)";
  return s.str();
}

template <int D>
std::string Simulation<D>::stepLimitText() const {
  const Communicator& comm = Communicator::world();
  const int owner = comm.first(stepLimit_.particle >= 0);
  return comm.broadcast(describeStepLimit(), owner < comm.size() ? owner : 0);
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
