#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pecm::io {

// Description of one material, stored as a group under /matters.
struct MatterInfo {
  std::string name;
  int id = 0;
  std::string className;
  std::string eosText;
};

// Run-wide metadata, as attributes of the root group (the provenance ones are written again
// by a restart: they describe the last run that wrote to the file).
struct RunInfo {
  std::string version;         // pecm_version attribute
  std::string method;          // e.g. "sph"
  int dimension = 1;           // 1, 2 or 3
  std::string sceneText;       // `scene`: the scene file's text as read
  std::string sceneFile;       // `scene_file`: its path as given
  std::string sceneSha256;     // `scene_sha256`: of sceneText
  std::string sceneEffective;  // `scene_effective`: TOML text with the overrides applied
  std::string overrides;       // `overrides`: the --set KEY=VALUE, one per line
  std::string plugins;         // `plugins`: "FILE sha256:HEX", one per line
  std::string buildFlags;      // `build_flags`
  std::vector<MatterInfo> matters;
};

// One snapshot of n particles; vectors are particle-major: x[i*D + d].
// The pointed-to arrays are not owned and must stay valid during writeSnapshot.
struct SnapshotView {
  double time = 0;
  long step = 0;
  std::size_t n = 0;
  const double* x = nullptr;
  const double* v = nullptr;
  const double* rho = nullptr;
  const double* e = nullptr;
  const double* p = nullptr;
  const double* c = nullptr;
  const double* h = nullptr;
  const double* m = nullptr;
  const std::int32_t* matter = nullptr;
  const std::int64_t* id = nullptr;
  // "complete" for a snapshot at an output time; the last snapshot of a run that stopped is
  // "aborted" (a guard stopped it, `reason` says why) or "interrupted" (a signal).
  std::string status = "complete";
  std::string reason;
  const std::int32_t* region = nullptr;  // 0 domain, 1 buffer (null: every particle 0)
  // A checkpoint holds every dataset (a restart point); another snapshot x, id, matter, m, rho and
  // the fields whose pointers are not null ([output] fields).
  bool checkpoint = true;
  // A file written by every rank together (Hdf5Writer's parallel mode): these n particles are
  // rows [offset, offset + n) of the snapshot's total rows. 0: n rows, this view all of them.
  std::size_t offset = 0;
  std::size_t total = 0;
};

// Global conserved quantities at one output time; only the first D momentum components are stored.
struct HistoryRow {
  double time = 0;
  double mass = 0;
  std::array<double, 3> momentum{};
  double kinetic = 0;
  double internal = 0;
  double total = 0;     // kinetic + internal
  double external = 0;  // energy added by sources outside the particles (a beam) since t = 0
};

// The /errors group: accuracy against the exact solution and conservation drifts, as float64
// attributes, plus the interface gap at every output time.
struct ErrorRecord {
  std::string exactSolution;  // "riemann", "noh", "sedov" or "none"
  std::vector<std::pair<std::string, double>> attributes;
  std::vector<double> gapTimes, gaps;
};

}  // namespace pecm::io
