#pragma once
// The point a restarted run continues from (`pecm run SCENE --restart FILE.h5`): the file's last
// snapshot that is not marked aborted, checked against the scene's particles, with what the run
// needs of the earlier part (the initial totals and the interface gaps at the earlier
// snapshots). Errors are bad input naming the file (exit 2). docs/output-format.md, "Restart".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/io/Hdf5Reader.hpp"

namespace pecm {

struct RestartPoint {
  io::SnapshotData state;             // the snapshot the run continues from
  std::size_t index = 0;              // its index in the file (the file keeps snapshots 0 .. index)
  io::HistoryRow initial;             // totals at t = 0
  double external = 0.0;              // the external-energy account at the snapshot
  double initialMomentumScale = 0.0;  // sum m |v| at t = 0
  std::vector<double> gapTimes, gaps;  // interface gap at snapshots 0 .. index
  std::vector<io::SnapshotInfo> kept;  // snapshots 0 .. index
};

// `id` and `matter` are the scene's particles (n of them); gapMatters the two matters of a
// two-state scene whose interface gap is measured. With `transfers` (a run with mass transfer)
// the snapshot's particles may be in another order and other matters: its ids must then be
// the scene's ids in some order, and its matters the scene's.
RestartPoint readRestartPoint(const std::filesystem::path& file, int dimension, std::size_t n,
                              const std::int64_t* id, const std::int32_t* matter, double tEnd,
                              std::optional<std::pair<int, int>> gapMatters,
                              bool transfers = false);

}  // namespace pecm

namespace pecm {

// What a restart file records of the run that wrote it: the effective scene (TOML text, the
// overrides applied), the scene file it came from, and the time its buffers were sized for
// (boundary.buffer_time, else run.t_end). Empty text for a file written before pecm recorded
// it. Errors (no such file, not a pecm output file) are bad input naming the file.
struct RecordedScene {
  std::string text;
  std::string file;
  std::string fileText;  // the scene file's text as the first run read it
  double bufferTime = 0.0;
};
RecordedScene readRecordedScene(const std::filesystem::path& file);

}  // namespace pecm
