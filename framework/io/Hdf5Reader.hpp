#pragma once
// Reads a pecm output file (docs/output-format.md): the root attributes, the list of snapshots
// with their time, step and status, any snapshot's fields and the history. Restarts
// (`pecm run --restart FILE.h5`) and tests use it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/io/Hdf5Writer.hpp"
#include "framework/io/OutputTypes.hpp"

namespace pecm::io {

// One snapshot's data, owned.
struct SnapshotData {
  double time = 0.0;
  long step = 0;
  std::string status, reason;
  std::vector<double> x, v, rho, e, p, c, h, m;
  std::vector<std::int32_t> matter;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> region;  // empty for a file written before pecm recorded it
  SnapshotView view() const;
};

struct SnapshotInfo {
  std::string name;  // "000003"
  double time = 0.0;
  long step = 0;
  std::string status;      // "complete", "aborted", "interrupted"
  bool checkpoint = true;  // every dataset (a restart point); else x, id and [output] fields
};

class Hdf5Reader {
 public:
  // Opens read-only; throws std::runtime_error naming the file if it is not a pecm output file.
  explicit Hdf5Reader(const std::filesystem::path& file);

  const std::filesystem::path& path() const { return path_; }
  // A string attribute of the root group ("" if absent): method, scene, status, status_reason.
  std::string attribute(const char* name) const;
  int dimension() const { return dimension_; }
  const std::vector<SnapshotInfo>& snapshots() const { return snapshots_; }
  SnapshotData read(std::size_t index) const;
  // Rows of /history, in order.
  std::vector<HistoryRow> history() const;

 private:
  std::filesystem::path path_;
  H5Handle file_;
  int dimension_ = 1;
  std::vector<SnapshotInfo> snapshots_;
};

}  // namespace pecm::io
