#include "framework/run/Restart.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"

namespace pecm {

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
    if (list[k].status != "aborted") {
      index = k;
      break;
    }
  }
  if (index == list.size()) {
    throw InputError(where + "the file holds no snapshot to continue from (" +
                     std::to_string(list.size()) + " snapshots, none complete)");
  }
  RestartPoint r;
  r.index = index;
  r.kept.assign(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(index) + 1);
  r.state = reader->read(index);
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
  const auto history = reader->history();
  if (history.size() < index + 1) {
    throw InputError(where + "the history has fewer rows than snapshots; the file is damaged");
  }
  r.initial = history.front();
  r.external = history[index].external;
  const io::SnapshotData first = index == 0 ? s : reader->read(0);
  for (std::size_t i = 0; i < n; ++i) {
    double v2 = 0.0;
    for (int d = 0; d < dimension; ++d) v2 += std::pow(first.v[dimension * i + d], 2);
    r.initialMomentumScale += first.m[i] * std::sqrt(v2);
  }
  if (gapMatters) {
    for (std::size_t k = 0; k <= index; ++k) {
      const io::SnapshotData earlier = k == index ? s : reader->read(k);
      r.gapTimes.push_back(earlier.time);
      r.gaps.push_back(
          interfaceGap(earlier.view(), dimension, gapMatters->first, gapMatters->second));
    }
  }
  return r;
}

}  // namespace pecm
