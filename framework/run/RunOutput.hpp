#pragma once
// The output files of a run (docs/output-format.md): the HDF5 file of snapshots, history and
// errors, and its XDMF index. Opened before the first step (an output folder that cannot be
// made or written is bad input, found before anything is written); a restart continues the
// file it restarts from (a copy of it, unless it is that file). A run without output
// (RunOptions::writeOutput = false) has an empty RunOutput whose writes do nothing.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "framework/io/Hdf5Writer.hpp"
#include "framework/io/OutputTypes.hpp"
#include "framework/io/XdmfWriter.hpp"
#include "framework/run/Restart.hpp"

namespace pecm {

// Which snapshots are checkpoints (every dataset, restart points) and what the others hold
// ([output] checkpoint_every, fields; docs/output-format.md).
struct OutputSelection {
  long checkpointRatio = 1;  // every k-th snapshot (0, k, 2k, ...) is a checkpoint
  // The others' datasets besides x, id, matter, m and rho (which the interface gap of a
  // restart's earlier snapshots needs); empty: every snapshot a checkpoint.
  std::vector<std::string> fields;
  double tEnd = 0.0;  // the last snapshot, at t_end, is a checkpoint
};

// Where a run's ranks write: alone (one rank), or every rank into the one HDF5 file (parallel
// HDF5, a distributed run), rank 0 the XDMF index.
struct OutputRanks {
  bool parallel = false;  // every rank opens the HDF5 file and writes its rows
  bool index = true;      // this rank writes the XDMF index
};

class RunOutput {
 public:
  RunOutput() = default;
  // Before the files are opened (by one rank: rank 0 of a distributed run): the output folder
  // (bad input if it cannot be made or written), an existing DIR/<stem>.h5 of another scene
  // file (bad input unless `force`), and a restart's copy of its file (unless it is the output).
  static void prepare(const std::filesystem::path& dir, const std::filesystem::path& h5File,
                      const io::RunInfo& info, const RestartPoint* restart,
                      const std::filesystem::path& restartFile, bool force);
  // Opens DIR/<stem>.h5 and .xdmf (after prepare) for a run of `particles` particles; with a
  // restart, the files go on after its snapshot. In parallel mode every rank constructs it.
  RunOutput(const std::filesystem::path& h5File, const std::filesystem::path& xdmfFile,
            const io::RunInfo& info, std::size_t particles, const RestartPoint* restart,
            OutputSelection selection = {}, OutputRanks ranks = {});

  bool writing() const { return h5_ != nullptr; }
  // A snapshot (with its status and reason) and its history row; in parallel mode this rank's
  // rows of it (view.offset, view.total), and the same row on every rank.
  void write(io::SnapshotView view, const io::HistoryRow& row, const std::string& status,
             const std::string& reason);
  void writeErrors(const io::ErrorRecord& errors) {
    if (h5_) h5_->writeErrors(errors);
  }
  // Sets the file's status and closes it.
  void finish(const std::string& status, const std::string& reason = {});

 private:
  std::unique_ptr<io::Hdf5Writer> h5_;
  std::unique_ptr<io::XdmfWriter> xdmf_;
  OutputSelection selection_;
};

}  // namespace pecm
