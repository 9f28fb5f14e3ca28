#include "framework/run/Restart.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"

#include <toml++/toml.h>

namespace pecm {

namespace {

// The snapshot a restart continues from, checked as the output contract has it (every dataset
// present, N x D or N values, finite, rho, h and m positive, ids unique): a damaged file is bad
// input that names the snapshot and the dataset, not a crash inside HDF5 or a run from NaN.
io::SnapshotData readChecked(const io::Hdf5Reader& reader, std::size_t index, int dimension,
                             const std::string& where) {
  const std::string snapshot = "snapshot " + reader.snapshots()[index].name + ": ";
  io::SnapshotData s;
  try {
    s = reader.read(index);
  } catch (const std::exception& e) {
    throw InputError(where + snapshot + e.what() + "; the file is damaged");
  }
  const std::size_t n = s.rho.size(), d = static_cast<std::size_t>(dimension);
  auto check = [&](const char* name, const std::vector<double>& values, std::size_t per,
                   bool positive) {
    if (values.size() != n * per) {
      throw InputError(where + snapshot + "dataset '" + name + "' has " +
                       std::to_string(values.size()) + " values, not " + std::to_string(n * per) +
                       " (" + std::to_string(n) + " particles); the file is damaged");
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (std::isfinite(values[k]) && (!positive || values[k] > 0.0)) continue;
      std::ostringstream m;
      m << where << snapshot << "dataset '" << name << "' holds " << values[k] << " at particle "
        << k / per << (positive ? " (it must be finite and > 0)" : " (it must be finite)")
        << "; the file is damaged";
      throw InputError(m.str());
    }
  };
  check("x", s.x, d, false);
  check("v", s.v, d, false);
  check("rho", s.rho, 1, true);
  check("e", s.e, 1, false);
  check("p", s.p, 1, false);
  check("c", s.c, 1, false);
  check("h", s.h, 1, true);
  check("m", s.m, 1, true);
  if (s.id.size() != n || s.matter.size() != n) {
    throw InputError(where + snapshot + "datasets 'id' and 'matter' have " +
                     std::to_string(s.id.size()) + " and " + std::to_string(s.matter.size()) +
                     " values, not " + std::to_string(n) + "; the file is damaged");
  }
  std::vector<std::int64_t> ids(s.id);
  std::sort(ids.begin(), ids.end());
  const auto twice = std::adjacent_find(ids.begin(), ids.end());
  if (twice != ids.end()) {
    throw InputError(where + snapshot + "dataset 'id' holds " + std::to_string(*twice) +
                     " twice; the file is damaged");
  }
  return s;
}

// A snapshot between checkpoints ([output] fields): x, id, matter, m and rho are all the
// interface gap needs of it.
io::SnapshotData readPositions(const io::Hdf5Reader& reader, std::size_t index, int dimension,
                               const std::string& where) {
  io::SnapshotData s;
  try {
    s = reader.read(index);
  } catch (const std::exception& e) {
    throw InputError(where + "snapshot " + reader.snapshots()[index].name + ": " + e.what() +
                     "; the file is damaged");
  }
  const std::size_t n = s.id.size();
  if (s.x.size() != n * static_cast<std::size_t>(dimension) || s.matter.size() != n ||
      s.m.size() != n || s.rho.size() != n) {
    throw InputError(where + "snapshot " + reader.snapshots()[index].name +
                     ": datasets 'x', 'matter', 'm' and 'rho' do not match 'id'; the file is "
                     "damaged");
  }
  return s;
}

}  // namespace

RestartPoint readRestartPoint(const std::filesystem::path& file, int dimension, std::size_t n,
                              const std::int64_t* id, const std::int32_t* matter, double tEnd,
                              std::optional<std::pair<int, int>> gapMatters, bool transfers) {
  const std::string where = "--restart " + file.string() + ": ";
  std::unique_ptr<io::Hdf5Reader> reader;
  try {
    reader = std::make_unique<io::Hdf5Reader>(file);
  } catch (const std::exception& e) {
    throw InputError(where + e.what() + "; give an output file of pecm run");
  }
  if (reader->dimension() != dimension) {
    throw InputError(where + "the file is a " + std::to_string(reader->dimension()) +
                     "D run, the scene is " + std::to_string(dimension) + "D");
  }
  const auto& list = reader->snapshots();
  std::size_t index = list.size();
  for (std::size_t k = list.size(); k-- > 0;) {
    if (list[k].status != "aborted" && list[k].checkpoint) {
      index = k;
      break;
    }
  }
  if (index == list.size()) {
    throw InputError(where + "the file holds no snapshot to continue from (" +
                     std::to_string(list.size()) + " snapshots, none a complete checkpoint)");
  }
  RestartPoint r;
  r.index = index;
  r.kept.assign(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(index) + 1);
  r.state = readChecked(*reader, index, dimension, where);
  const io::SnapshotData& s = r.state;
  bool same = s.rho.size() == n;
  if (transfers && same) {
    // Ids are a permutation of the scene's (which are 0 .. n-1 in the scene's order).
    // (The caller checks the matters: grouped in id order.)
    std::vector<bool> seen(n, false);
    for (std::size_t i = 0; same && i < n; ++i) {
      const std::int64_t k = s.id[i];
      same = k >= 0 && k < static_cast<std::int64_t>(n) && !seen[static_cast<std::size_t>(k)];
      if (same) seen[static_cast<std::size_t>(k)] = true;
    }
  }
  for (std::size_t i = 0; !transfers && same && i < n; ++i) {
    same = s.id[i] == id[i] && s.matter[i] == matter[i];
  }
  if (!same) {
    throw InputError(where + "its particles (" + std::to_string(s.rho.size()) +
                     ") are not the scene's (" + std::to_string(n) +
                     "): restart with the scene and overrides that wrote the file");
  }
  if (!(s.time < tEnd)) {
    std::ostringstream m;
    m << where << "its last snapshot is at t = " << s.time << " s, not before run.t_end = " << tEnd
      << " s; raise run.t_end to continue the run";
    throw InputError(m.str());
  }
  std::vector<io::HistoryRow> history;
  try {
    history = reader->history();
  } catch (const std::exception& e) {
    throw InputError(where + "the history: " + e.what() + "; the file is damaged");
  }
  if (history.size() < index + 1) {
    throw InputError(where + "the history has fewer rows than snapshots; the file is damaged");
  }
  r.initial = history.front();
  r.external = history[index].external;
  const io::SnapshotData first = index == 0 ? s : readChecked(*reader, 0, dimension, where);
  for (std::size_t i = 0; i < n; ++i) {
    double v2 = 0.0;
    for (int d = 0; d < dimension; ++d) v2 += std::pow(first.v[dimension * i + d], 2);
    r.initialMomentumScale += first.m[i] * std::sqrt(v2);
  }
  if (gapMatters) {
    for (std::size_t k = 0; k <= index; ++k) {
      const io::SnapshotData earlier = k == index ? s
                                       : list[k].checkpoint
                                           ? readChecked(*reader, k, dimension, where)
                                           : readPositions(*reader, k, dimension, where);
      r.gapTimes.push_back(earlier.time);
      r.gaps.push_back(
          interfaceGap(earlier.view(), dimension, gapMatters->first, gapMatters->second));
    }
  }
  return r;
}

RecordedScene readRecordedScene(const std::filesystem::path& file) {
  const std::string where = "--restart " + file.string() + ": ";
  RecordedScene r;
  try {
    const io::Hdf5Reader reader(file);
    r.text = reader.attribute("scene_effective");
    r.file = reader.attribute("scene_file");
    r.fileText = reader.attribute("scene");
  } catch (const std::exception& e) {
    throw InputError(where + e.what() + "; give an output file of pecm run");
  }
  if (r.text.empty()) return r;
  try {
    const toml::table scene = toml::parse(r.text);
    r.bufferTime = scene["boundary"]["buffer_time"].value<double>().value_or(
        scene["run"]["t_end"].value<double>().value_or(0.0));
  } catch (const toml::parse_error& e) {
    throw InputError(where + "its scene_effective attribute is not TOML (" +
                     std::string(e.description()) + "); the file is damaged");
  }
  return r;
}

}  // namespace pecm
