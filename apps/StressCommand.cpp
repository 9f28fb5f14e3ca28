// pecm stress --methods LIST --scenes FILE,FILE,... --axis KEY=V1,V2,... [--axis ...]
//             [--jobs N] [--timeout S] [--set KEY=VALUE]... [--out DIR]
// The stability map (docs/stability.md): every method x scene x combination of the axes' values
// runs as a child `pecm run` (N at a time), and each run is classified from its exit code and
// its output file, read back:
//   stable  - exit 0; the file complete; every snapshot finite with rho > 0; the total energy
//             never more than doubled or lost (|E - E0| < |E0| at every history row);
//   stopped - exit 3; the message names the particle, its matter, the time and the step; the file
//             marked aborted; every snapshot written finite;
//   failed  - anything else: a crash, a hang (--timeout), a non-finite value written, a stop that
//             does not say where, an unbounded energy. Each is a bug.
// Writes DIR/stress.csv (one row per run) and DIR/stress.md (the map: a row per method and
// scene, a column per combination of all axes but the last, one letter per value of the last
// axis: s stable, T stopped, F failed; then the counts and the reasons of the stops). The runs
// use a copy of this program in DIR/program (useProgramCopy), safe from rebuilds.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "apps/ChildRun.hpp"
#include "apps/Commands.hpp"
#include "framework/base/Errors.hpp"
#include "framework/io/Hdf5Reader.hpp"

namespace pecm {

namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Cell {
  std::string method, scene;
  std::vector<std::string> values;  // one per axis
  std::string verdict = "failed", detail;
  int status = -1;
  double wall = 0.0, energyDrift = 0.0;
  std::string steps;
};

// Every combination of the values of the first `count` axes, the first axis varying slowest.
std::vector<std::vector<std::string>> combinations(const std::vector<Axis>& axes,
                                                   std::size_t count) {
  std::vector<std::vector<std::string>> out = {{}};
  for (std::size_t a = 0; a < count; ++a) {
    std::vector<std::vector<std::string>> next;
    for (const auto& prefix : out) {
      for (const auto& v : axes[a].values) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    out = next;
  }
  return out;
}

bool finite(const std::vector<double>& f) {
  return std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); });
}

// Reads a run's output back; "" if it holds to the class's promises, else what is wrong.
std::string checkOutput(const std::filesystem::path& file, bool complete, double& drift) {
  if (!std::filesystem::exists(file)) return "no output file";
  try {
    io::Hdf5Reader r(file);
    const std::string status = r.attribute("status");
    if (status != (complete ? "complete" : "aborted")) return "file status '" + status + "'";
    for (std::size_t k = 0; k < r.snapshots().size(); ++k) {
      const io::SnapshotData s = r.read(k);
      if (!(finite(s.x) && finite(s.v) && finite(s.rho) && finite(s.e) && finite(s.p) &&
            finite(s.c))) {
        return "snapshot " + std::to_string(k) + " holds a non-finite value";
      }
      if (std::any_of(s.rho.begin(), s.rho.end(), [](double v) { return !(v > 0.0); })) {
        return "snapshot " + std::to_string(k) + " holds a density <= 0";
      }
    }
    const auto history = r.history();
    drift = 0.0;
    for (const auto& row : history) {
      drift = std::max(
          drift, std::abs(row.total - history.front().total) / std::abs(history.front().total));
    }
    if (complete && !(drift < 1.0)) return "the total energy is not bounded";
  } catch (const std::exception& e) {
    return std::string("unreadable output: ") + e.what();
  }
  return "";
}

void classify(Cell& c, const ChildRun& run, const std::filesystem::path& h5) {
  c.status = run.status;
  c.wall = run.wall;
  c.steps = run.field("steps");
  if (run.timedOut) {
    c.detail = "timed out (a hang)";
  } else if (run.status == 0 || run.status == 3) {
    const bool stopped = run.status == 3;
    const std::string problem = checkOutput(h5, !stopped, c.energyDrift);
    const std::string& m = run.lastError;
    const bool named = m.find("particle") != std::string::npos &&
                       m.find("matter '") != std::string::npos &&
                       m.find("t = ") != std::string::npos && m.find("step") != std::string::npos;
    if (!problem.empty()) {
      c.detail = problem;
    } else if (stopped && !named) {
      c.detail = "stopped without naming particle, matter, time and step: " + m;
    } else {
      c.verdict = stopped ? "stopped" : "stable";
      c.detail = stopped ? m.substr(m.find(' ') + 1) : "";
    }
  } else {
    c.detail = "exit " + std::to_string(run.status) + ": " + run.lastError;
  }
  if (c.verdict == "stable") {  // keep the files of the others
    std::filesystem::remove(h5);
    std::filesystem::remove(std::filesystem::path(h5).replace_extension(".xdmf"));
  }
}

// The kind of a stop, for the summary: its message up to the first number or colon.
std::string stopKind(const std::string& detail) {
  const std::size_t end = detail.find_first_of(":0123456789");
  std::string kind = detail.substr(0, end);
  while (!kind.empty() && (kind.back() == ' ' || kind.back() == '=')) kind.pop_back();
  return kind;
}

void writeTables(const std::vector<Cell>& cells, const std::vector<Axis>& axes,
                 const std::vector<std::string>& methods, const std::vector<std::string>& scenes,
                 const std::filesystem::path& out) {
  std::ofstream csv(out / "stress.csv");
  csv << "method,scene";
  for (const auto& a : axes) csv << "," << a.key;
  csv << ",class,exit,steps,wall_s,energy_drift,detail\n";
  for (const Cell& c : cells) {
    csv << c.method << "," << c.scene;
    for (const auto& v : c.values) csv << "," << v;
    csv << "," << c.verdict << "," << c.status << "," << c.steps << "," << c.wall << ","
        << c.energyDrift << "," << csvQuote(c.detail) << "\n";
  }
  // The map: columns are the combinations of all axes but the last.
  const auto columns = combinations(axes, axes.size() - 1);
  std::ofstream md(out / "stress.md");
  std::map<std::string, int> counts;
  std::map<std::string, int> kinds;
  for (const Cell& c : cells) {
    ++counts[c.verdict];
    if (c.verdict == "stopped") ++kinds[c.method + ": " + stopKind(c.detail)];
  }
  md << "Runs: " << cells.size() << "; stable " << counts["stable"] << ", stopped "
     << counts["stopped"] << ", failed " << counts["failed"] << ".\n\n";
  md << "Each cell: one letter per " << axes.back().key << " in (";
  for (std::size_t k = 0; k < axes.back().values.size(); ++k)
    md << (k ? ", " : "") << axes.back().values[k];
  md << "): s stable, T stopped, F failed.\n\n| method | scene |";
  for (const auto& col : columns) {
    md << " ";
    for (std::size_t a = 0; a < col.size(); ++a) md << (a ? ", " : "") << col[a];
    md << " |";
  }
  md << "\n|---|---|";
  for (std::size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& method : methods) {
    for (const auto& scene : scenes) {
      md << "| " << method << " | " << std::filesystem::path(scene).stem().string() << " |";
      for (const auto& col : columns) {
        md << " ";
        for (const Cell& c : cells) {
          if (c.method != method || c.scene != scene) continue;
          if (!std::equal(col.begin(), col.end(), c.values.begin())) continue;
          md << (c.verdict == "stable" ? 's' : c.verdict == "stopped" ? 'T' : 'F');
        }
        md << " |";
      }
      md << "\n";
    }
  }
  md << "\nStops by kind (method: message up to its first number):\n\n| stops | kind "
        "|\n|---|---|\n";
  for (const auto& [kind, n] : kinds) md << "| " << n << " | " << kind << " |\n";
  bool anyFailed = false;
  for (const Cell& c : cells) {
    if (c.verdict != "failed") continue;
    if (!anyFailed) md << "\nFailed runs:\n\n";
    anyFailed = true;
    md << "- " << c.method << " " << std::filesystem::path(c.scene).stem().string();
    for (std::size_t a = 0; a < axes.size(); ++a) md << " " << axes[a].key << "=" << c.values[a];
    md << ": " << c.detail << "\n";
  }
}

}  // namespace

int commandStress(const CommandOptions& options) {
  if (options.methods.empty()) throw InputError("pecm stress: give the methods with --methods");
  const std::vector<std::string> scenes = splitList(options.scenesList);
  if (scenes.empty()) throw InputError("pecm stress: give the scenes with --scenes A.toml,B.toml");
  std::vector<Axis> axes;
  for (const std::string& a : options.axes) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--axis: expected KEY=V1,V2,... (got '" + a + "')");
    axes.push_back({a.substr(0, eq), splitList(a.substr(eq + 1))});
    if (axes.back().values.empty()) throw InputError("--axis " + a + ": no values");
  }
  if (axes.empty()) throw InputError("pecm stress: give at least one --axis KEY=V1,V2,...");
  if (options.jobs < 1) throw InputError("pecm stress: --jobs must be at least 1");

  std::vector<Cell> cells;
  const auto combos = combinations(axes, axes.size());
  for (const auto& method : options.methods) {
    for (const auto& scene : scenes) {
      for (const auto& values : combos) {
        Cell c;
        c.method = method;
        c.scene = scene;
        c.values = values;
        cells.push_back(c);
      }
    }
  }
  auto overrides = [&](const Cell& c) {
    std::vector<std::string> set = options.overrides;
    for (std::size_t a = 0; a < axes.size(); ++a) set.push_back(axes[a].key + "=" + c.values[a]);
    return set;
  };
  // Before anything runs: every method and scene with the axes' first values, and every value
  // of every axis with the first method and scene (building a run is not free: the exact
  // solution is solved; all combinations of a full map take minutes).
  auto check = [&](const Cell& c) {
    CommandOptions one = options;
    one.scene = c.scene;
    one.method = c.method;
    one.overrides = overrides(c);
    checkScene(one);
  };
  for (const Cell& c : cells) {
    if (c.values == combos.front()) check(c);
  }
  for (std::size_t a = 0; a < axes.size(); ++a) {
    for (const auto& v : axes[a].values) {
      Cell c = cells.front();
      c.values[a] = v;
      check(c);
    }
  }
  const std::filesystem::path out = options.outDir;
  std::filesystem::create_directories(out / "runs");
  useProgramCopy(out / "program");
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t k = next++; k < cells.size(); k = next++) {
      if (options.interrupt && *options.interrupt) return;  // a signal: start no more runs
      Cell& c = cells[k];
      const std::string stem =
          std::filesystem::path(c.scene).stem().string() + "-" + c.method + "-" + std::to_string(k);
      const std::filesystem::path dir = out / "runs" / stem;
      std::vector<std::string> args = {c.scene,   "--method", c.method,
                                       "--quiet", "--out",    dir.string()};
      args.insert(args.end(),
                  {"--threads", std::to_string(options.threads > 0 ? options.threads : 1)});
      for (const auto& s : overrides(c)) {
        args.push_back("--set");
        args.push_back(s);
      }
      std::filesystem::create_directories(dir);
      const ChildRun run = runChild(args, dir / "run.log", options.timeout);
      classify(c, run, dir / (std::filesystem::path(c.scene).stem().string() + ".h5"));
      std::lock_guard<std::mutex> lock(print);
      std::printf("  %4zu/%zu %-16s %-12s", k + 1, cells.size(), c.method.c_str(),
                  std::filesystem::path(c.scene).stem().c_str());
      for (const auto& v : c.values) std::printf(" %s", v.c_str());
      std::printf("  %s (%.1f s)\n", c.verdict.c_str(), c.wall);
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (long j = 0; j < options.jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (options.interrupt && *options.interrupt) {
    throw InterruptedError("pecm stress: stopped by signal " + std::to_string(*options.interrupt) +
                               " after the runs under way; no tables written",
                           *options.interrupt);
  }
  writeTables(cells, axes, options.methods, scenes, out);
  long failed = 0;
  for (const Cell& c : cells) failed += c.verdict == "failed";
  std::printf("wrote %s and %s: %zu runs, %ld failed\n", (out / "stress.csv").c_str(),
              (out / "stress.md").c_str(), cells.size(), failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace pecm
