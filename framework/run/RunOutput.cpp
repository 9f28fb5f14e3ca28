#include "framework/run/RunOutput.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "framework/base/Errors.hpp"
#include "framework/io/Hdf5Reader.hpp"

namespace pecm {

namespace {

// Two scenes with the same stem (scenes/2d/noh.toml, scenes/3d/noh.toml) write the same
// DIR/noh.h5: the second is refused unless forced, rather than silently replacing the first's
// results. A rerun of the same scene (the same file, or the same text) replaces its output.
void refuseOverwritingAnotherScene(const std::filesystem::path& h5File, const io::RunInfo& info,
                                   bool force) {
  if (force || !std::filesystem::exists(h5File)) return;
  std::string earlier, earlierSha256;
  try {
    const io::Hdf5Reader reader(h5File);
    earlier = reader.attribute("scene_file");
    earlierSha256 = reader.attribute("scene_sha256");
  } catch (const std::exception&) {
    return;  // not a pecm output file: replaced, as before
  }
  // The same scene: the same file, or a file with the same text (run from another folder).
  if (earlier.empty() || earlierSha256 == info.sceneSha256 ||
      std::filesystem::weakly_canonical(earlier) ==
          std::filesystem::weakly_canonical(info.sceneFile)) {
    return;
  }
  throw InputError("--out: " + h5File.string() + " holds the results of " + earlier +
                   ", another scene with the same name as " + info.sceneFile +
                   "; give another --out, or --force to replace them");
}

}  // namespace

void RunOutput::prepare(const std::filesystem::path& dir, const std::filesystem::path& h5File,
                        const io::RunInfo& info, const RestartPoint* restart,
                        const std::filesystem::path& restartFile, bool force) {
  std::error_code failed;
  std::filesystem::create_directories(dir, failed);
  if (failed || access(dir.c_str(), W_OK) != 0) {
    throw InputError("--out " + dir.string() + ": cannot write the output folder (" +
                     (failed ? failed.message() : std::string("no write permission")) +
                     "); give a folder that can be created and written");
  }
  if (!restart) {
    refuseOverwritingAnotherScene(h5File, info, force);
    return;
  }
  std::error_code same;
  if (!std::filesystem::equivalent(restartFile, h5File, same)) {
    std::filesystem::copy_file(restartFile, h5File,
                               std::filesystem::copy_options::overwrite_existing);
  }
}

RunOutput::RunOutput(const std::filesystem::path& h5File, const std::filesystem::path& xdmfFile,
                     const io::RunInfo& info, std::size_t particles, const RestartPoint* restart,
                     OutputSelection selection, OutputRanks ranks)
    : selection_(std::move(selection)) {
  std::vector<std::string> names;
  for (const io::MatterInfo& m : info.matters) {
    if (m.id >= 0 && static_cast<std::size_t>(m.id) >= names.size()) names.resize(m.id + 1);
    if (m.id >= 0) names[static_cast<std::size_t>(m.id)] = m.name;
  }
  if (ranks.index) {
    xdmf_ = std::make_unique<io::XdmfWriter>(xdmfFile, h5File.filename().string(), info.dimension,
                                             names);
  }
  if (restart) {
    h5_ = std::make_unique<io::Hdf5Writer>(h5File, io::Hdf5Writer::Resume{restart->index + 1},
                                           ranks.parallel);
    h5_->writeProvenance(info);
    for (const io::SnapshotInfo& s : restart->kept) {
      if (!xdmf_) break;
      xdmf_->addSnapshot(s.name, s.time, particles,
                         s.checkpoint ? std::vector<std::string>{} : selection_.fields);
    }
  } else {
    h5_ = std::make_unique<io::Hdf5Writer>(h5File, info, ranks.parallel);
    if (info.dimension == 1) h5_->writeZeros(particles);
  }
}

void RunOutput::write(io::SnapshotView view, const io::HistoryRow& row, const std::string& status,
                      const std::string& reason) {
  if (!h5_) return;
  view.status = status;
  view.reason = reason;
  const std::size_t index = h5_->snapshotCount();
  view.checkpoint = selection_.fields.empty() ||
                    index % static_cast<std::size_t>(selection_.checkpointRatio) == 0 ||
                    status != "complete" || view.time >= selection_.tEnd * (1.0 - 1e-12);
  if (!view.checkpoint) {
    auto keep = [&](const char* name) {
      return std::find(selection_.fields.begin(), selection_.fields.end(), name) !=
             selection_.fields.end();
    };
    if (!keep("v")) view.v = nullptr;
    if (!keep("e")) view.e = nullptr;
    if (!keep("p")) view.p = nullptr;
    if (!keep("c")) view.c = nullptr;
    if (!keep("h")) view.h = nullptr;
    if (!keep("region")) view.region = nullptr;
  }
  h5_->writeSnapshot(view);
  h5_->appendHistory(row);
  char name[16];
  std::snprintf(name, sizeof name, "%06zu", h5_->snapshotCount() - 1);
  std::vector<std::string> fields;
  if (!view.checkpoint) {
    fields = selection_.fields;
    fields.insert(fields.end(), {"x", "id", "matter", "m", "rho"});
  }
  if (xdmf_) xdmf_->addSnapshot(name, view.time, view.total > 0 ? view.total : view.n, fields);
}

void RunOutput::finish(const std::string& status, const std::string& reason) {
  if (!h5_) return;
  h5_->setStatus(status, reason);
  h5_->close();
}

}  // namespace pecm
