// The time loop of a Simulation: steps with ARKODE, snapshots at every output time
// (SimulationOutput.cpp), periodic wrapping, progress, clean stops on signals and the final
// report.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/catalog/EosModule.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"
#include "framework/io/Hdf5Writer.hpp"
#include "framework/io/XdmfWriter.hpp"
#include "framework/run/Collective.hpp"
#include "framework/run/Conservation.hpp"
#include "framework/run/Plausibility.hpp"
#include "framework/run/Provenance.hpp"
#include "framework/run/Restart.hpp"
#include "framework/run/RunGuards.hpp"
#include "framework/run/RunOutput.hpp"
#include "framework/run/Simulation.hpp"

#include "framework/diagnostics/RadialMetrics.hpp"
#include "framework/time/ArkodeIntegrator.hpp"
#include "framework/time/BinnedLeapfrogIntegrator.hpp"
#include "framework/time/LeapfrogIntegrator.hpp"

namespace pecm {

namespace {

// Rank 0's error record on every rank (one rank: the record).
io::ErrorRecord sharedRecord(io::ErrorRecord r) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) return r;
  r.exactSolution = comm.broadcast(r.exactSolution, 0);
  std::string names;
  std::vector<double> values;
  for (const auto& [name, value] : r.attributes) {
    names += name + "\n";
    values.push_back(value);
  }
  names = comm.broadcast(names, 0);
  values = comm.broadcast(values, 0);
  r.attributes.clear();
  std::size_t k = 0;
  for (std::size_t at = 0, end; (end = names.find('\n', at)) != std::string::npos; at = end + 1) {
    r.attributes.emplace_back(names.substr(at, end - at), values[k++]);
  }
  r.gapTimes = comm.broadcast(r.gapTimes, 0);
  r.gaps = comm.broadcast(r.gaps, 0);
  return r;
}

}  // namespace

template <int D>
double Simulation<D>::advance(TimeIntegrator& integrator, double tOut) {
  beginStep();
  try {
    return integrator.step(tOut);
  } catch (const StepCollapseError& e) {
    throw UnstableError(std::string(e.what()) + "; " + stepLimitText());
  } catch (const NonPhysicalStateError& e) {
    std::ostringstream s;
    s << e.what() << "; at step " << integrator.steps() + 1 << " no step down to 2^-"
      << TimeIntegrator::kMaxHalvings << " of the stable one keeps the state physical"
      << "; likely cause: " << RunGuards<D>::likelyCause(scene_.integrator.cfl);
    throw UnstableError(s.str());
  }
}

template <int D>
void Simulation<D>::stepLoop(RunContext& run, double& t) {
  const double tEnd = scene_.tEnd;
  const double every = scene_.outputEvery;
  const double tolerance = 1e-12 * tEnd;
  long nextOutput = 1;
  while (static_cast<double>(nextOutput) * every <= t + tolerance) ++nextOutput;
  while (t < tEnd - tolerance) {
    TimeIntegrator& integrator = run.integrator();
    const double tOut = std::min(tEnd, static_cast<double>(nextOutput) * every);
    t = advance(integrator, tOut);
    // The accepted state's smoothing lengths (the guards read them); its stage is prepared
    // once, by the next step's first right-hand side (or an output).
    if (variableH_ && !densitySummation_) updateSmoothingLengths(cloud_.rho());
    // The particle order (1D) is the whole cloud's: a distributed run checks it on rank 0.
    const bool wholeOrder = distributed_ && D == 1 && scene_.guards.particleOrder;
    if (wholeOrder) {
      gatherCloud();
      // The guard follows the particles by id; the gathered rows are in the one-rank order.
      if (scheduler_->transfersMatter() && writesOutput()) orderGatheredById();
    }
    collectively([&] {
      const std::string limit = stepLimitText();
      if (!wholeOrder || writesOutput()) {
        run.guards->afterStep(wholeOrder ? gathered_ : cloud_, t, integrator.steps(), stepLimit_.dt,
                              scene_.integrator.cfl, limit);
      }
    });
    bool wrapped = false;
    for (const auto& b : boundaries_) wrapped |= b->wrap(cloud_.x(), cloud_.size());
    // A reflected particle's rates are the mirror of those held: the integrator starts again.
    bool reflected = false;
    for (const auto& b : boundaries_)
      reflected |= b->reflect(cloud_.x(), cloud_.v(), cloud_.size());
    // On every rank when on one (as one run restarts its integrator for any particle).
    const Communicator& comm = Communicator::world();
    wrapped = comm.any(wrapped);
    reflected = comm.any(reflected);
    if (reflected) {
      integrator.reset();
    } else if (wrapped) {
      integrator.wrapped();
    }
    const std::vector<Index> moved = transferMatter(t);
    // (A rank may hold none of the moved particles. A distributed run's order guard names
    // particles by id: it is not renumbered.)
    if (comm.any(!moved.empty())) {
      if (!distributed_) run.guards->renumber(moved);
      integrator.reset();
    }
    collectively([&] { updateSummedDensity(t); });
    if (run.options.progress) {
      run.options.progress({t, tEnd, integrator.lastStep(), run.wall(), integrator.steps()});
    }
    if (t >= tOut - tolerance) {
      writeOutput(*run.out, run.summary.report, t, integrator.steps(), "complete", {});
      ++nextOutput;
      // A snapshot is a restart point: the run goes on from it as a run restarted there does
      // (neighbour lists rebuilt, first stable step from the rates at this state, ARKODE reset),
      // so that a restart reproduces the uninterrupted run bitwise.
      neighbors_.invalidate();
      haveRates_ = false;
      integrator.reset();
      // A summation that solves h starts again from the snapshot's h, as a restart does.
      if (summationSolvesH_) resumeSolvedH(t);
      // Particles change ranks here, where one rank's run starts again too (bitwise the same
      // run on any rank count, docs/distributed.md).
      migrateIfMoved(run, t);
    }
    // A signal to any rank stops every rank after the same step.
    const double signal =
        comm.max(run.options.interrupt ? static_cast<double>(*run.options.interrupt) : 0.0);
    if (signal > 0.0) interrupt(run, t, t < tOut - tolerance, static_cast<int>(signal));
  }
}

template <int D>
void Simulation<D>::interrupt(RunContext& run, double t, bool betweenOutputs, int signal) {
  std::ostringstream s;
  s << "stopped by signal " << signal << " at t = " << t << " s after " << run.integrator().steps()
    << " steps";
  if (Communicator::world().any(run.out->writing())) {
    s << "; " << run.summary.h5File.string()
      << " holds every snapshot so far, the last one at this time";
  }
  if (betweenOutputs) {
    stopOutput(*run.out, run.summary.report, t, run.integrator().steps(), "interrupted", s.str());
  } else {
    run.out->finish("interrupted", s.str());
  }
  throw InterruptedError(s.str(), signal);
}

template <int D>
RunSummary Simulation<D>::run(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // The first stable step takes the rates at the run's own state: rates that a caller's rhs()
  // left in its own buffer before the run are not the run's (and that buffer may be gone).
  haveRates_ = false;
  RunSummary summary;
  summary.method = scene_.method;
  summary.particles = globalParticles_;
  summary.modules = scheduler_->moduleNames();
  summary.exactFailure = exactFailure_;
  if (options.explain) options.explain(explain());
  const std::optional<RestartPoint> restart = loadRestart(options);
  RunOutput out = openOutput(options, restart ? &*restart : nullptr, summary);

  double t = 0.0;
  double scale0 = 0.0;
  if (restart) {
    restoreState(restart->state);
    // The external-energy account: each rank holds its part, the snapshot's on rank 0.
    if (double* external = cloud_.layout.external(cloud_.state.data())) {
      *external = writesOutput() ? restart->external : 0.0;
    }
    t = restart->state.time;
    collectively([&] { updateSummedDensity(t); });
    summary.initial = restart->initial;
    scale0 = restart->initialMomentumScale;
    summary.report.gapTimes = restart->gapTimes;
    summary.report.gaps = restart->gaps;
  } else {
    // One section each: a section's reductions stand before anything that may throw.
    collectively([&] { updateSummedDensity(t); });
    collectively([&] { settleSmoothingLengths(t); });
    if (pressureStart_) collectively([&] { startFromPressure(); });
    if (massStart_) collectively([&] { startFromMass(t); });
    summary.initial = writeOutput(out, summary.report, t, 0, "complete", {});
    scale0 = wholeMomentumScale();
  }
  std::unique_ptr<TimeIntegrator> stepper = makeIntegrator(t);
  summary.integrator = stepper->describe();
  RunGuards<D> guards(scene_.guards, matterView_,
                      scene_.boundary[0][0] == "periodic" ? domain_.length(0) : 0.0);
  if (distributed_ && D == 1 && scene_.guards.particleOrder) {
    guards.start(wholeInitialX_.data(), writesOutput() ? globalParticles_ : 0);
  } else {
    guards.start(initialX_.data(), cloud_.size());
  }
  if (restart) stepper->setSteps(restart->state.step);

  RunContext run{options, summary, &out, &stepper, &guards, start};
  try {
    stepLoop(run, t);
  } catch (const UnstableError& e) {
    stopOutput(out, summary.report, t, run.integrator().steps(), "aborted", e.what());
    throw;
  }
  const TimeIntegrator& integrator = run.integrator();
  const Communicator& comm = Communicator::world();
  blockCloud();
  summary.final = historyRow(t);
  summary.momentumScale = std::max(scale0, wholeMomentumScale());
  // The exact solutions' errors and the interface gaps read the whole cloud (rank 0's).
  if (radial_ || riemann_ || !interfaceGaps_.empty()) gatherCloud();
  summary.steps = integrator.steps();
  summary.rhsEvaluations = integrator.rhsEvaluations() + run.carriedRhs;
  // Each rank counts its own particles' updates (individual steps update only some), those of
  // the integrators that migrations replaced included.
  summary.particleUpdates =
      comm.sum(std::int64_t{integrator.particleUpdates(cloud_.size()) + run.carriedUpdates});
  summary.implicitEvaluations = integrator.implicitEvaluations() + run.carriedImplicit;
  summary.linearIterations = integrator.linearIterations() + run.carriedLinear;
  // (A parallel vector counts the lengths of all ranks.)
  summary.integratorReals = integrator.workspaceReals();
  summary.rejectedSteps = integrator.rejectedSteps() + run.carriedRejected;
  summary.neighborBuilds = neighbors_.buildCount();
  summary.neighborLists = static_cast<long>(comm.sum(std::int64_t{neighbors_.gatheredLists()}));
  summary.endTime = t;
  summary.orderInversionSteps = guards.inversionSteps();
  summary.deepestInversion = guards.deepestInversion();
  summary.moduleReports = scheduler_->reports();
  summary.ranks = comm.size();
  summary.migrations = migrations_;
  summary.rebalances = rebalances_;
  summary.haloParticles = static_cast<long>(comm.sum(static_cast<std::int64_t>(halo_.count())));
  summary.haloNeighbours = static_cast<long>(comm.max(static_cast<double>(halo_.neighbourRanks())));
  summary.haloExchanges = halo_.exchanges();
  summary.haloBytes = comm.sum(halo_.bytesSent());
  summary.exchangeSeconds = comm.max(halo_.exchangeSeconds());
  summary.settleSeconds = comm.max(HaloExchange::settleSeconds());
  collectively([&] {
    if (writesOutput()) finishReport(summary);
  });
  // Rank 0's record, which every rank of a parallel file writes.
  const io::ErrorRecord record = sharedRecord(errorRecord(summary.report));
  collectively([&] {
    out.writeErrors(record);
    out.finish("complete");
  });
  summary.wallSeconds = run.wall();
  return summary;
}

template <int D>
std::unique_ptr<TimeIntegrator> Simulation<D>::makeIntegrator(double t) {
  // Each callback is a collective section: a failure on one rank is one on all.
  TimeIntegrator::Rhs explicitRhs = [this](double tt, const double* y, double* ydot) {
    collectively([&] { rhs(tt, y, ydot); });
  };
  TimeIntegrator::StableStep stable = [this](double tt, const double* y) {
    collectively([&] { localStableStep(tt, y); });
    return reduceStableStep();
  };
  TimeIntegrator::Validate validate = [this](double tt, const double* y) {
    collectively([&] { checkPhysicalState(stateView(tt, y), matterView_); });
  };
  if (scene_.integrator.type == "leapfrog-bins") {
    BinnedLeapfrogIntegrator::SubsetRhs subset = [this](double tt, const double* y, double* ydot,
                                                        std::span<const Index> active,
                                                        double* ownStep) {
      collectively([&] { rhsSubset(tt, y, ydot, active, ownStep); });
      // The smallest limit of all ranks, for the guards (+inf where none is active).
      const double global = Communicator::world().min(stepLimit_.dt);
      if (stepLimit_.dt != global) stepLimit_ = StepLimit{global, -1, "another rank's"};
    };
    BinnedLeapfrogIntegrator::Neighbours neighbours =
        [this](std::size_t i, std::vector<Index>& out) { realNeighbours(i, out); };
    return std::make_unique<BinnedLeapfrogIntegrator>(
        cloud_.state.data(), cloud_.state.size(), cloud_.size(), D, t, scene_.integrator,
        std::move(subset), std::move(neighbours), std::move(validate), binRanks());
  }
  if (scene_.integrator.type == "leapfrog") {
    return std::make_unique<LeapfrogIntegrator>(
        cloud_.state.data(), cloud_.state.size(), D * cloud_.size(), t, scene_.integrator,
        std::move(explicitRhs), std::move(stable), std::move(validate));
  }
  return std::make_unique<ArkodeIntegrator>(
      cloud_.state.data(), cloud_.state.size(), t, scene_.integrator, std::move(explicitRhs),
      std::move(stable), std::move(validate),
      scheduler_->hasImplicit()
          ? TimeIntegrator::Rhs([this](double tt, const double* y, double* ydot) {
              collectively([&] { rhsImplicit(tt, y, ydot); });
            })
          : TimeIntegrator::Rhs());
}

template <int D>
void Simulation<D>::finishReport(RunSummary& summary) const {
  ErrorReport& r = summary.report;
  const io::HistoryRow& a = summary.initial;
  const io::HistoryRow& b = summary.final;
  // Energy added from outside (a beam, a burn's chemical energy) is not a conservation error;
  // the drift is relative to the larger of the initial energy and the energy added (a charge
  // at rest with e = 0 starts with none).
  const double scale = std::max(std::abs(a.total), std::abs(b.external - a.external));
  r.dERel = ((b.total - b.external) - (a.total - a.external)) / scale;
  double dp = 0.0;
  for (int d = 0; d < 3; ++d) dp += std::pow(b.momentum[d] - a.momentum[d], 2);
  r.dPRel = summary.momentumScale > 0.0 ? std::sqrt(dp) / summary.momentumScale : 0.0;
  r.time = summary.endTime;
  if (radial_) {
    r.haveExact = true;
    r.exact = radial_->name();
    r.validUntil = radial_->validUntil();
    r.radial = radialErrors(*radial_, snapshot(summary.endTime, summary.steps), D, scene_.dx);
    r.errors = r.radial.errors;
    r.gapMax = r.overheat = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (!interfaceGaps_.empty()) {
    const io::SnapshotView end = snapshot(summary.endTime, summary.steps);
    const auto gap = gapTrackerInRows().measure(end);
    r.interfaceParticles = interfaceGaps_.size();
    r.interfaceGapMean = gap.mean;
    r.interfaceGapFinal = gap.max;
    if (gap.worst >= 0) {
      for (int d = 0; d < D; ++d) r.interfaceGapFinalAt[d] = end.x[D * gap.worst + d];
    }
    r.gapMax = -kInfinity;
    for (double g : r.gaps) r.gapMax = std::max(r.gapMax, g);
  }
  if (!riemann_) return;
  r.haveExact = true;
  r.exact = "riemann";
  r.validUntil = riemann_->validUntil();
  const io::SnapshotView s = snapshot(summary.endTime, summary.steps);
  r.errors = riemannErrors(*riemann_, s, D);
  r.overheat = centerOverheat(*riemann_, s, D, initialXInRows().data(), scene_.dx);
  r.gapMax = -kInfinity;
  for (double g : r.gaps) r.gapMax = std::max(r.gapMax, g);
}

io::ErrorRecord errorRecord(const ErrorReport& r) {
  io::ErrorRecord out;
  out.exactSolution = r.haveExact ? r.exact : "none";
  out.attributes = {{"time", r.time}, {"dE_rel", r.dERel}, {"dP_rel", r.dPRel}};
  if (r.haveExact && r.exact != "riemann") {
    for (std::size_t k = 0; k < kErrorFields.size(); ++k) {
      out.attributes.push_back({std::string("L1_") + kErrorFields[k], r.errors.l1[k]});
      out.attributes.push_back({std::string("L1n_") + kErrorFields[k], r.errors.l1n[k]});
    }
    const RadialReport& q = r.radial;
    out.attributes.insert(out.attributes.end(), {{"measure_radius", q.measureRadius},
                                                 {"shock_radius", q.shockRadius},
                                                 {"shock_radius_exact", q.shockRadiusExact},
                                                 {"plateau_rho", q.plateauRho},
                                                 {"plateau_rho_exact", q.plateauRhoExact},
                                                 {"center_rho", q.centerRho},
                                                 {"center_rho_exact", q.centerRhoExact},
                                                 {"exact_valid_until", r.validUntil}});
  } else if (r.interfaceParticles > 0) {
    out.attributes.insert(out.attributes.end(),
                          {{"gap_max", r.gapMax},
                           {"interface_gap_final", r.interfaceGapFinal},
                           {"interface_gap_mean", r.interfaceGapMean},
                           {"interface_gap_final_x", r.interfaceGapFinalAt[0]},
                           {"interface_gap_final_y", r.interfaceGapFinalAt[1]},
                           {"interface_gap_final_z", r.interfaceGapFinalAt[2]},
                           {"interface_particles", static_cast<double>(r.interfaceParticles)}});
    out.gapTimes = r.gapTimes;
    out.gaps = r.gaps;
  } else if (r.haveExact) {
    for (std::size_t k = 0; k < kErrorFields.size(); ++k) {
      out.attributes.push_back({std::string("L1_") + kErrorFields[k], r.errors.l1[k]});
      out.attributes.push_back({std::string("L1n_") + kErrorFields[k], r.errors.l1n[k]});
    }
    out.attributes.push_back({"gap_max", r.gapMax});
    out.attributes.push_back({"overheat", r.overheat});
    out.attributes.push_back({"exact_valid_until", r.validUntil});
    out.gapTimes = r.gapTimes;
    out.gaps = r.gaps;
  }
  return out;
}

RunSummary runScene(const Scene& scene, const Catalog& catalog, const RunOptions& options,
                    bool run) {
  auto go = [&](auto simulation) {
    const Plausibility plausible = checkPlausibility(*simulation, scene);
    if (options.strict && !plausible.findings.empty()) {
      std::string all;
      for (const auto& f : plausible.findings) all += (all.empty() ? "" : "\n  ") + f;
      throw InputError(all +
                       "\n  (--strict makes these findings errors; docs/decisions.md, "
                       "\"Plausibility checks\")");
    }
    if (options.warn) {
      for (const auto& f : plausible.findings) options.warn(f);
    }
    RunSummary summary = run ? simulation->run(options) : RunSummary{};
    summary.warnings = plausible.findings;
    summary.estimate = plausible.estimate.describe();
    return summary;
  };
  switch (scene.dimension) {
    case 1:
      return go(std::make_unique<Simulation<1>>(scene, catalog));
    case 2:
      return go(std::make_unique<Simulation<2>>(scene, catalog));
    default:
      return go(std::make_unique<Simulation<3>>(scene, catalog));
  }
}

// The members defined in this file; the others are instantiated in Simulation.cpp.
template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
