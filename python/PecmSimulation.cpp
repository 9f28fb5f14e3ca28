// The run behind pecm.Simulation: loads the scene as `pecm run` does, builds the Simulation of
// its dimension and runs it through Simulation::run; the fields and the reported numbers after.
#include "python/PecmSimulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/run/Plausibility.hpp"
#include "physics/PhysicsBuiltins.hpp"

namespace pecm::python {

namespace {

template <int D>
class RunnerOf final : public Runner {
 public:
  RunnerOf(const Scene& scene, const Catalog& catalog)
      : simulation_(scene, catalog), scene_(scene) {}

  std::vector<std::string> warnings() const override {
    return checkPlausibility(simulation_, scene_).findings;
  }

  RunSummary run(const RunOptions& options) override { return simulation_.run(options); }

  FieldCopy fields(Moment moment) const override {
    const ParticleCloud<D>& cloud = simulation_.cloud();
    const std::size_t n = cloud.size();
    FieldCopy f;
    f.n = n;
    f.dimension = D;
    f.x.assign(cloud.x(), cloud.x() + D * n);
    f.v.assign(cloud.v(), cloud.v() + D * n);
    // The density a snapshot holds: the state's, or the summation under density summation
    // (which the run computes first).
    const double* rho = moment == Moment::Built ? cloud.rho() : simulation_.density();
    f.rho.assign(rho, rho + n);
    f.e.assign(cloud.e(), cloud.e() + n);
    auto real = [n](const auto& values) {
      using T = typename std::decay_t<decltype(values)>::value_type;
      return std::vector<T>(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n));
    };
    f.h = real(cloud.h);
    f.m = real(cloud.m);
    f.matter = real(cloud.matter);
    f.id = real(cloud.id);
    f.region = real(cloud.region);
    // p and c as Simulation::updateDerived gives them at an output, into the copies (the
    // simulation's own arrays stay untouched).
    f.p.resize(n);
    f.c.resize(n);
    for (const SubstantialMatter* m : simulation_.matters()) {
      const auto b = static_cast<std::size_t>(m->begin());
      const auto len = static_cast<std::size_t>(m->end() - m->begin());
      m->updateState({f.rho.data() + b, len}, {f.e.data() + b, len}, {f.p.data() + b, len},
                     {f.c.data() + b, len});
    }
    return f;
  }

 private:
  Simulation<D> simulation_;
  const Scene& scene_;
};

}  // namespace

PySimulation::PySimulation(const std::filesystem::path& scene,
                           const std::vector<std::string>& overrides, const std::string& method,
                           const std::vector<std::string>& plugins) {
  if (scene.empty()) throw InputError("no scene file given (pecm.Simulation(\"SCENE.toml\"))");
  // The overrides in the order `pecm run --method NAME --set ...` applies them.
  std::vector<std::string> all;
  if (!method.empty()) all.push_back("run.method=\"" + method + "\"");
  all.insert(all.end(), overrides.begin(), overrides.end());
  scene_ = std::make_unique<Scene>(Scene::parse(SceneDocument::load(scene, all)));
  catalog_ = std::make_unique<Catalog>();
  registerBuiltins(*catalog_);
  const auto dir = std::filesystem::absolute(scene).parent_path();
  for (const auto& p : scene_->plugins) {
    catalog_->loadPlugin(p, dir, scene_->root.location("plugins") + ": plugins");
  }
  for (const auto& p : plugins) {
    catalog_->loadPlugin(p, std::filesystem::current_path(), "plugins=");
  }
  switch (scene_->dimension) {
    case 1:
      runner_ = std::make_unique<RunnerOf<1>>(*scene_, *catalog_);
      break;
    case 2:
      runner_ = std::make_unique<RunnerOf<2>>(*scene_, *catalog_);
      break;
    default:
      runner_ = std::make_unique<RunnerOf<3>>(*scene_, *catalog_);
      break;
  }
  warnings_ = runner_->warnings();
}

PySimulation::~PySimulation() = default;

void PySimulation::run(const std::filesystem::path& outDir,
                       const std::function<bool()>& stopRequested) {
  State expected = State::Built;
  if (!state_.compare_exchange_strong(expected, State::Running)) {
    throw std::runtime_error(expected == State::Running
                                 ? "this simulation is running (in another thread)"
                                 : "this simulation has run; make a new pecm.Simulation to run "
                                   "again");
  }
  RunOptions options;
  options.writeOutput = !outDir.empty();
  if (options.writeOutput) options.outDir = outDir;
  options.interrupt = &stop_;
  // Called after every step; it only records where the run is (and asks for a stop), so the
  // run's numbers are those of `pecm run`.
  auto lastPoll = std::chrono::steady_clock::now();
  options.progress = [&](const Progress& p) {
    time_ = p.t;
    steps_ = p.step;
    // The step loop's test for its last output (SimulationRun.cpp, stepLoop).
    if (p.t >= p.tEnd - 1e-12 * p.tEnd) final_ = runner_->fields(Runner::Moment::Run);
    if (!stopRequested) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastPoll < std::chrono::milliseconds(200)) return;
    lastPoll = now;
    if (stopRequested()) stop_ = SIGINT;
  };
  try {
    summary_ = runner_->run(options);
  } catch (const UnstableError&) {
    state_ = State::Aborted;
    throw;
  } catch (const InterruptedError&) {
    state_ = State::Interrupted;
    throw;
  } catch (...) {
    state_ = State::Failed;
    throw;
  }
  time_ = summary_.endTime;
  steps_ = summary_.steps;
  exactSolution_ = summary_.report.haveExact ? summary_.report.exact : "none";
  state_ = State::Complete;
}

std::string PySimulation::status() const {
  switch (state_.load()) {
    case State::Built:
      return "built";
    case State::Running:
      return "running";
    case State::Complete:
      return "complete";
    case State::Aborted:
      return "aborted";
    case State::Interrupted:
      return "interrupted";
    default:
      return "failed";
  }
}

FieldCopy PySimulation::fields() const {
  if (state_ == State::Running) {
    throw std::runtime_error("fields(): the simulation is running (in another thread)");
  }
  if (state_ == State::Built) return runner_->fields(Runner::Moment::Built);
  if (state_ == State::Complete && final_) return *final_;
  return runner_->fields(Runner::Moment::Run);
}

std::vector<std::pair<std::string, double>> PySimulation::metrics() const {
  if (state_ != State::Complete) {
    throw std::runtime_error("metrics(): the run is " + status() +
                             "; metrics exist after a complete run()");
  }
  const RunSummary& s = summary_;
  const ErrorReport& r = s.report;
  // The /errors attributes first (time, dE_rel, dP_rel, L1_*, L1n_*, gap_max, ...).
  std::vector<std::pair<std::string, double>> out = errorRecord(r).attributes;
  auto add = [&out](const std::string& key, double value) {
    const bool known =
        std::any_of(out.begin(), out.end(), [&](const auto& kv) { return kv.first == key; });
    if (!known) out.emplace_back(key, value);
  };
  // Then the rest of the `result:` line, unrounded.
  if (r.haveExact && r.exact == "riemann") add("mean_rho", r.errors.meanAbsRho);
  if (!r.haveExact && r.interfaceParticles > 0) add("interface_gap_mean", r.interfaceGapMean);
  add("steps", static_cast<double>(s.steps));
  add("wall_s", s.wallSeconds);
  add("mass_drift", std::abs(s.final.mass - s.initial.mass) / s.initial.mass);
  add("particles", static_cast<double>(s.particles));
  add("rhs_evals", static_cast<double>(s.rhsEvaluations));
  add("rejected_steps", static_cast<double>(s.rejectedSteps));
  add("updates", static_cast<double>(s.particleUpdates));
  add("neighbor_builds", static_cast<double>(s.neighborBuilds));
  add("neighbor_lists", static_cast<double>(s.neighborLists));
  add("integrator_bytes_per_particle",
      8.0 * static_cast<double>(s.integratorReals) / static_cast<double>(s.particles));
  add("inversion_steps", static_cast<double>(s.orderInversionSteps));
  add("inversion_depth", s.deepestInversion);
  add("threads", static_cast<double>(threadCount()));
  if (s.implicitEvaluations > 0) {
    add("implicit_evals", static_cast<double>(s.implicitEvaluations));
    add("linear_iters", static_cast<double>(s.linearIterations));
  }
  return out;
}

}  // namespace pecm::python
