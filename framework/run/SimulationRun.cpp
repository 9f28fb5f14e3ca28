// The time loop of a Simulation: steps with ARKODE, snapshots at every output time, history
// rows, periodic wrapping, progress and clean stops on signals.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "framework/core/Errors.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"
#include "framework/io/Hdf5Writer.hpp"
#include "framework/io/XdmfWriter.hpp"
#include "framework/run/Conservation.hpp"
#include "framework/run/EosModule.hpp"
#include "framework/run/Simulation.hpp"
#include "framework/time/ArkodeIntegrator.hpp"

namespace pecm {

template <int D>
io::SnapshotView Simulation<D>::snapshot(double t, long step) const {
  io::SnapshotView s;
  s.time = t;
  s.step = step;
  s.n = cloud_.size();
  s.x = cloud_.x();
  s.v = cloud_.v();
  s.rho = density();
  s.e = cloud_.e();
  s.p = cloud_.p.data();
  s.c = cloud_.c.data();
  s.h = cloud_.h.data();
  s.m = cloud_.m.data();
  s.matter = cloud_.matter.data();
  s.id = cloud_.id.data();
  return s;
}

template <int D>
RunSummary Simulation<D>::run(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunSummary summary;
  summary.method = scene_.method;
  summary.particles = cloud_.size();
  summary.modules = scheduler_->moduleNames();
  summary.exactFailure = exactFailure_;

  std::unique_ptr<io::Hdf5Writer> h5;
  std::unique_ptr<io::XdmfWriter> xdmf;
  if (options.writeOutput) {
    // An output folder that cannot be made or written is bad input (exit 2), found before
    // anything is written.
    std::error_code failed;
    std::filesystem::create_directories(options.outDir, failed);
    if (failed || access(options.outDir.c_str(), W_OK) != 0) {
      throw InputError("--out " + options.outDir.string() + ": cannot write the output folder (" +
                       (failed ? failed.message() : std::string("no write permission")) +
                       "); give a folder that can be created and written");
    }
    const std::string stem = options.outStem.empty() ? scene_.stem() : options.outStem;
    summary.h5File = options.outDir / (stem + ".h5");
    summary.xdmfFile = options.outDir / (stem + ".xdmf");
    io::RunInfo info;
    info.version = PECM_VERSION;
    info.method = scene_.method;
    info.dimension = D;
    info.sceneText = scene_.document->text();
    for (const auto& m : matters_) {
      info.matters.push_back({m->name(), m->id(), m->className(), m->describe()});
    }
    h5 = std::make_unique<io::Hdf5Writer>(summary.h5File, info);
    if (D == 1) h5->writeZeros(cloud_.size());
    xdmf =
        std::make_unique<io::XdmfWriter>(summary.xdmfFile, summary.h5File.filename().string(), D);
  }
  ErrorReport& report = summary.report;
  auto output = [&](double t, long step) {
    updateDerived();
    const io::HistoryRow row = conservationTotals(cloud_, t);
    if (riemann_) {
      report.gapTimes.push_back(t);
      report.gaps.push_back(
          interfaceGap(snapshot(t, step), D, riemann_->left().id(), riemann_->right().id()));
    }
    if (h5) {
      h5->writeSnapshot(snapshot(t, step));
      h5->appendHistory(row);
      char name[16];
      std::snprintf(name, sizeof name, "%06zu", h5->snapshotCount() - 1);
      xdmf->addSnapshot(name, t, cloud_.size());
    }
    return row;
  };

  double t = 0.0;
  updateSummedDensity(t);
  summary.initial = output(t, 0);
  const double scale0 = momentumScale(cloud_);
  ArkodeIntegrator integrator(
      cloud_.state.data(), cloud_.state.size(), t, scene_.integrator,
      [this](double tt, const double* y, double* ydot) { rhs(tt, y, ydot); },
      [this](double tt, const double* y) { return stableStep(tt, y); },
      [this](double tt, const double* y) {
        prepareStage(tt, y);
        checkPhysicalState(stage_, matterView_);
      });

  const double tEnd = scene_.tEnd;
  const double every = scene_.outputEvery;
  long nextOutput = 1;
  const double tolerance = 1e-12 * tEnd;
  // A stable step below kCollapse of the first one stops the run (reliability: a collapsing
  // step is an instability, not a slow run).
  constexpr double kCollapse = 1e-6;
  double firstStableStep = 0.0;
  while (t < tEnd - tolerance) {
    const double tOut = std::min(tEnd, static_cast<double>(nextOutput) * every);
    beginStep();
    try {
      t = integrator.step(tOut);
    } catch (const StepCollapseError& e) {
      throw UnstableError(std::string(e.what()) + "; " + describeStepLimit());
    }
    if (firstStableStep == 0.0) firstStableStep = stepLimit_.dt;
    if (stepLimit_.dt < kCollapse * firstStableStep) {
      std::ostringstream s;
      s.precision(6);
      s << "the time step collapsed at t = " << t << " s, step " << integrator.steps()
        << ": the stable step " << stepLimit_.dt << " s is below " << kCollapse
        << " of the first one (" << firstStableStep << " s); " << describeStepLimit();
      throw UnstableError(s.str());
    }
    bool wrapped = false;
    for (const auto& b : boundaries_) wrapped |= b->wrap(cloud_.x(), cloud_.size());
    if (wrapped) integrator.reset();
    updateSummedDensity(t);
    prepareStage(t, cloud_.state.data());
    if (options.progress) {
      options.progress({t, tEnd, integrator.lastStep(), wall(), integrator.steps()});
    }
    if (t >= tOut - tolerance) {
      output(t, integrator.steps());
      ++nextOutput;
    }
    if (options.interrupt && *options.interrupt) {
      if (t < tOut - tolerance) output(t, integrator.steps());
      std::ostringstream s;
      s << "interrupted at t = " << t << " s after " << integrator.steps() << " steps";
      if (h5) s << "; " << summary.h5File.string() << " holds every snapshot written so far";
      throw std::runtime_error(s.str());
    }
  }
  summary.final = conservationTotals(cloud_, t);
  summary.momentumScale = std::max(scale0, momentumScale(cloud_));
  summary.steps = integrator.steps();
  summary.rhsEvaluations = integrator.rhsEvaluations();
  summary.integratorReals = integrator.workspaceReals();
  summary.rejectedSteps = integrator.rejectedSteps();
  summary.neighborBuilds = neighbors_.buildCount();
  summary.endTime = t;
  finishReport(summary);
  if (h5) {
    h5->writeErrors(errorRecord(report));
    h5->close();
  }
  summary.wallSeconds = wall();
  return summary;
}

template <int D>
void Simulation<D>::finishReport(RunSummary& summary) const {
  ErrorReport& r = summary.report;
  const io::HistoryRow& a = summary.initial;
  const io::HistoryRow& b = summary.final;
  r.dERel = (b.total - a.total) / std::abs(a.total);
  double dp = 0.0;
  for (int d = 0; d < 3; ++d) dp += std::pow(b.momentum[d] - a.momentum[d], 2);
  r.dPRel = summary.momentumScale > 0.0 ? std::sqrt(dp) / summary.momentumScale : 0.0;
  r.time = summary.endTime;
  if (!riemann_) return;
  r.haveExact = true;
  r.validUntil = riemann_->validUntil();
  const io::SnapshotView s = snapshot(summary.endTime, summary.steps);
  r.errors = riemannErrors(*riemann_, s, D);
  r.overheat = centerOverheat(*riemann_, s, D, initialX_.data(), scene_.dx);
  r.gapMax = -kInfinity;
  for (double g : r.gaps) r.gapMax = std::max(r.gapMax, g);
}

io::ErrorRecord errorRecord(const ErrorReport& r) {
  io::ErrorRecord out;
  out.exactSolution = r.haveExact ? "riemann" : "none";
  out.attributes = {{"time", r.time}, {"dE_rel", r.dERel}, {"dP_rel", r.dPRel}};
  if (r.haveExact) {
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
  auto go = [&](auto simulation) { return run ? simulation->run(options) : RunSummary{}; };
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
