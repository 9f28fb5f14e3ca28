// The snapshots and output files of a Simulation: the views a snapshot writes (the whole cloud,
// or this rank's block of a distributed run), the files opened and written (docs/output-format.md)
// and a restart's state.
#include <algorithm>
#include <cmath>

#include "framework/base/Errors.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"
#include "framework/run/Collective.hpp"
#include "framework/run/Provenance.hpp"
#include "framework/run/Restart.hpp"
#include "framework/run/RunOutput.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {
namespace {

// The view of a cloud's particles, with density rho.
template <int D>
io::SnapshotView viewOf(const ParticleCloud<D>& cloud, const double* rho, double t, long step) {
  io::SnapshotView s;
  s.time = t;
  s.step = step;
  s.n = cloud.size();
  s.x = cloud.x();
  s.v = cloud.v();
  s.rho = rho;
  s.e = cloud.e();
  s.p = cloud.p.data();
  s.c = cloud.c.data();
  s.h = cloud.h.data();
  s.m = cloud.m.data();
  s.matter = cloud.matter.data();
  s.id = cloud.id.data();
  s.region = cloud.region.data();
  return s;
}

}  // namespace

template <int D>
io::SnapshotView Simulation<D>::snapshot(double t, long step) const {
  // The whole cloud: this one, or on rank 0 of a distributed run the gathered one.
  return viewOf(wholeCloud(), wholeDensity(), t, step);
}

template <int D>
io::SnapshotView Simulation<D>::outputView(double t, long step) const {
  if (!distributed_) return snapshot(t, step);
  io::SnapshotView s = viewOf(blocked_, blocked_.rho(), t, step);
  s.offset = blockOffset_;
  s.total = globalParticles_;
  return s;
}

template <int D>
void Simulation<D>::restoreState(const io::SnapshotData& s) {
  // A snapshot is the whole cloud in the one-rank order: on several ranks each takes its
  // particles' rows, and the partition starts again from the snapshot.
  const std::size_t n = cloud_.size();
  auto row = [&](std::size_t i) { return distributed_ ? static_cast<std::size_t>(serial_[i]) : i; };
  double* x = cloud_.x();
  double* v = cloud_.v();
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      x[D * i + d] = s.x[D * row(i) + d];
      v[D * i + d] = s.v[D * row(i) + d];
    }
    cloud_.e()[i] = s.e[row(i)];
    // Under summation the state's rho is not used (its rate is zero) and keeps its initial value.
    if (!densitySummation_) cloud_.rho()[i] = s.rho[row(i)];
    // The masses too: a run may have set them at its start (summation_start = "mass").
    cloud_.m[i] = s.m[row(i)];
    cloud_.h[i] = s.h[row(i)];
  }
  double hMax = 0.0;
  for (std::size_t i = 0; i < n; ++i) hMax = std::max(hMax, cloud_.h[i]);
  if (variableH_) range_ = support_ * Communicator::world().max(hMax);
  repartition(s.x.data());
}

template <int D>
std::optional<RestartPoint> Simulation<D>::loadRestart(const RunOptions& options) {
  if (options.restartFile.empty()) return std::nullopt;
  std::optional<std::pair<int, int>> gapMatters;
  if (riemann_) gapMatters = std::make_pair(riemann_->left().id(), riemann_->right().id());
  const bool transfers = scheduler_->transfersMatter();
  // Every rank reads the whole snapshot and checks it against the whole scene's particles.
  std::vector<std::int64_t> wholeId;
  if (distributed_) {
    wholeId.resize(globalParticles_);
    for (std::size_t i = 0; i < globalParticles_; ++i) wholeId[i] = static_cast<std::int64_t>(i);
  }
  std::optional<RestartPoint> restart;
  // (Collective: every rank has closed the file before rank 0 writes to it.)
  collectively([&] {
    restart = readRestartPoint(options.restartFile, D, globalParticles_,
                               distributed_ ? wholeId.data() : cloud_.id.data(),
                               distributed_ ? wholeMatter_.data() : cloud_.matter.data(),
                               scene_.tEnd, gapMatters, transfers);
  });
  if (transfers && !adoptOrder(restart->state.id, restart->state.matter)) {
    throw InputError("--restart " + options.restartFile.string() +
                     ": its particles are not grouped by matter; the file is damaged");
  }
  return restart;
}

template <int D>
RunOutput Simulation<D>::openOutput(const RunOptions& options, const RestartPoint* restart,
                                    RunSummary& summary) const {
  if (!options.writeOutput) return {};
  const std::string stem = options.outStem.empty() ? scene_.stem() : options.outStem;
  summary.h5File = options.outDir / (stem + ".h5");
  summary.xdmfFile = options.outDir / (stem + ".xdmf");
  io::RunInfo info;
  const Provenance provenance = provenanceOf(scene_, catalog_);
  info.version = provenance.version;
  info.method = scene_.method;
  info.dimension = D;
  info.sceneText = scene_.document->originText();
  info.sceneFile = provenance.sceneFile;
  info.sceneSha256 = provenance.sceneSha256;
  info.sceneEffective = provenance.effectiveScene;
  for (const auto& o : provenance.overrides) info.overrides += o + "\n";
  info.plugins = provenance.pluginsText();
  info.buildFlags = provenance.buildFlags;
  for (const auto& m : matters_) {
    info.matters.push_back({m->name(), m->id(), m->className(), m->describe()});
  }
  OutputSelection selection;
  selection.checkpointRatio = scene_.checkpointRatio;
  selection.fields = scene_.outputFields;
  selection.tEnd = scene_.tEnd;
  // Rank 0 checks and prepares; then every rank of a distributed run opens the one file
  // (parallel HDF5) and rank 0 the XDMF index.
  collectively([&] {
    if (writesOutput()) {
      RunOutput::prepare(options.outDir, summary.h5File, info, restart, options.restartFile,
                         options.force);
    }
  });
  RunOutput out;
  collectively([&] {
    out = RunOutput(summary.h5File, summary.xdmfFile, info, globalParticles_, restart, selection,
                    OutputRanks{distributed_, writesOutput()});
  });
  return out;
}

template <int D>
io::HistoryRow Simulation<D>::writeOutput(RunOutput& out, ErrorReport& report, double t, long step,
                                          const std::string& status, const std::string& reason) {
  collectively([&] { updateDerived(); });
  // Every rank its block of places: the history sums in the one-rank order, and its rows.
  blockCloud();
  const io::HistoryRow row = historyRow(t);
  // The interface gaps read the whole cloud: rank 0 measures them on the gathered one.
  const bool gaps = riemann_ || !interfaceGaps_.empty();
  if (gaps) gatherCloud();
  collectively([&] {
    if (gaps && writesOutput()) {
      report.gapTimes.push_back(t);
      report.gaps.push_back(riemann_ ? interfaceGap(snapshot(t, step), D, riemann_->left().id(),
                                                    riemann_->right().id())
                                     : gapTrackerInRows().measure(snapshot(t, step)).max);
    }
    out.write(outputView(t, step), row, status, reason);
  });
  return row;
}

// A run that stops writes the state it stopped at as a last snapshot marked with the reason
// (if that state is finite) and the file's status; earlier snapshots stay as they are.
template <int D>
void Simulation<D>::stopOutput(RunOutput& out, ErrorReport& report, double t, long step,
                               const std::string& status, const std::string& reason) {
  const Communicator& comm = Communicator::world();
  if (!comm.any(out.writing())) return;
  bool finite = true;
  for (double value : cloud_.state) finite &= std::isfinite(value);
  finite = !comm.any(!finite);
  try {
    if (finite) writeOutput(out, report, t, step, status, reason);
  } catch (const std::exception&) {
    finite = false;
  }
  if (!out.writing()) return;
  out.finish(status, finite
                         ? reason
                         : reason + " (the state it stopped at is not finite and was not written)");
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
