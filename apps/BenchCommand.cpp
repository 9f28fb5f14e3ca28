// pecm bench SCENE --methods LIST [--integrators LIST] [--ladder KEY=V1,V2,... |
//            --variant NAME:KEY=V[;KEY=V]...] [--repeat N] [--append] [--tag NAME]
//            [--set KEY=VALUE]...
//            [--out DIR]
// --append adds the rows to an existing DIR/<scene>-bench.csv (rungs run with different
// --repeat or methods in one table); --tag NAME writes the method as METHOD/NAME, so that runs
// of one method with different --set options stay apart in the table and the figure.
// Work-precision runs: every (method, integrator, ladder value) is run N times (default 3) as
// a child process `pecm run` (so the time is the whole process's, start-up and output
// included, and the peak memory its own: wait4's ru_maxrss). One row per combination in
// DIR/<scene>-bench.csv: the median and the smallest wall time, steps, right-hand-side
// evaluations, particles, peak RSS, L1 rho and mean_rho (docs/metrics.md), and the figure
// DIR/<scene>-bench.png (apps/plot_bench.py): error against wall time, log-log, one line per
// method and integrator. Integrators are named presets (kIntegrators below) or "scene" (the
// scene's own [integrator]). Every combination is checked (pecm check) before anything runs.
// --ranks 1,2,4: each rung on each rank count under mpirun (ChildRun.hpp; a build with MPI), the
// ranks column saying which, and the line of each count beyond the first gives its speed-up
// over the first count's median (a strong-scaling table: apps/plot_bench.py writes it into the
// .md). Without --ranks the runs are plain processes and the column says 1.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/ChildRun.hpp"
#include "apps/Commands.hpp"
#include "framework/base/Errors.hpp"
#include "framework/run/Provenance.hpp"
#include "framework/run/Version.hpp"

namespace pecm {

namespace {

struct IntegratorPreset {
  const char* name;
  std::vector<std::string> overrides;
};

const std::vector<IntegratorPreset> kIntegrators = {
    {"scene", {}},
    {"ssprk3-cfl",
     {"integrator.type=\"arkode_erk\"", "integrator.table=\"ssprk3\"", "integrator.step=\"cfl\""}},
    {"leapfrog", {"integrator.type=\"leapfrog\"", "integrator.step=\"cfl\""}},
    {"leapfrog-bins", {"integrator.type=\"leapfrog-bins\"", "integrator.step=\"cfl\""}},
    {"heun-euler-adaptive",
     {"integrator.table=\"ARKODE_HEUN_EULER_2_1_2\"", "integrator.step=\"adaptive\""}},
    {"bogacki-shampine-adaptive",
     {"integrator.table=\"ARKODE_BOGACKI_SHAMPINE_4_2_3\"", "integrator.step=\"adaptive\""}},
};

const IntegratorPreset& preset(const std::string& name) {
  std::string valid;
  for (const auto& p : kIntegrators) {
    if (name == p.name) return p;
    valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError("--integrators: unknown integrator '" + name + "'. Valid integrators: " + valid);
}

// One row of the table (the header in commandBench).
void writeRow(std::ofstream& f, const std::string& stem, const std::string& method,
              const std::string& integrator, const std::string& ladderKey, const std::string& value,
              bool ok, const ChildRun& last, const std::vector<double>& walls, double median,
              const std::string& sceneSha256, const std::vector<std::string>& overrides, int ranks,
              const std::string& tag) {
  f << csvQuote(stem) << "," << method << (tag.empty() ? "" : "/" + tag) << "," << integrator << ","
    << ladderKey << "," << value << "," << (ok ? "completed" : "stopped") << ","
    << last.field("particles") << "," << last.field("steps") << "," << last.field("rhs_evals")
    << ",";
  if (ok) {
    f << median << "," << walls.front() << "," << walls.size() << ","
      << static_cast<double>(last.peakKb) / 1024.0;
  } else {
    f << ",,,";
  }
  f << "," << last.field("L1_rho") << "," << last.field("mean_rho") << ",";
  // Particle updates, energy drift; for Noh and Sedov the shock radius's relative error and the
  // peak density.
  f << last.field("updates") << "," << last.field("dE_rel") << ",";
  const std::string radius = last.field("shock_radius");
  const std::string exact = last.field("shock_radius_exact");
  if (ok && !radius.empty() && !exact.empty() && std::stod(exact) > 0.0) {
    f << std::stod(radius) / std::stod(exact) - 1.0;
  }
  f << "," << last.field("plateau_rho") << "," << csvQuote(ok ? "" : last.lastError) << ","
    << csvQuote(joinOverrides(overrides)) << "," << sceneSha256 << "," << csvQuote(programVersion())
    << "," << csvQuote(buildFlags()) << "," << ranks << "\n";
}

}  // namespace

int commandBench(const CommandOptions& options) {
  if (options.methods.empty()) throw InputError("pecm bench: give the methods with --methods");
  if (options.repeat < 1) throw InputError("pecm bench: --repeat must be at least 1");
  std::vector<std::string> integrators = options.integrators;
  if (integrators.empty()) integrators = {"scene"};
  for (const auto& i : integrators) preset(i);
  // 0: no mpirun.
  std::vector<int> rankCounts(options.ranks.begin(), options.ranks.end());
  if (rankCounts.empty()) rankCounts = {0};
  if (!options.ranks.empty()) {
#ifndef PECM_WITH_MPI
    throw InputError(
        "--ranks: this pecm is built without MPI (PECM_WITH_MPI=OFF); build it with "
        "MPI and Zoltan (make deps) to run on ranks");
#endif
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0) {
      throw InputError("--ranks: mpirun is not on PATH (Debian: openmpi-bin, make deps)");
    }
  }
  std::string ladderKey;
  std::vector<std::string> ladder = {""};
  if (!options.ladder.empty()) {
    const auto eq = options.ladder.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--ladder: expected KEY=V1,V2,... (got '" + options.ladder + "')");
    ladderKey = options.ladder.substr(0, eq);
    ladder = splitList(options.ladder.substr(eq + 1));
    if (ladder.empty()) throw InputError("--ladder: no values after '" + ladderKey + "='");
  }
  // --variant NAME:KEY=V;KEY=V: each variant is a rung of its own overrides (ladder_key
  // "variant", ladder_value NAME); "NAME:" alone is the scene as it is.
  std::map<std::string, std::vector<std::string>> variantOverrides;
  if (!options.variants.empty()) {
    if (!options.ladder.empty())
      throw InputError("pecm bench: give --ladder or --variant, not both");
    ladderKey = "variant";
    ladder.clear();
    for (const auto& v : options.variants) {
      const auto colon = v.find(':');
      if (colon == std::string::npos || colon == 0)
        throw InputError("--variant: expected NAME:KEY=V[;KEY=V]... (got '" + v + "')");
      const std::string name = v.substr(0, colon);
      if (variantOverrides.count(name)) throw InputError("--variant: '" + name + "' given twice");
      ladder.push_back(name);
      auto& set = variantOverrides[name];
      std::stringstream rest(v.substr(colon + 1));
      for (std::string o; std::getline(rest, o, ';');) {
        if (!o.empty()) set.push_back(o);
      }
    }
  }
  auto overridesFor = [&](const std::string& integrator, const std::string& value) {
    std::vector<std::string> set = options.overrides;
    for (const auto& o : preset(integrator).overrides) set.push_back(o);
    if (!variantOverrides.empty()) {
      for (const auto& o : variantOverrides.at(value)) set.push_back(o);
    } else if (!ladderKey.empty()) {
      set.push_back(ladderKey + "=" + value);
    }
    return set;
  };
  // Check every combination before anything runs (the finest rung is checked by its run).
  for (const auto& m : options.methods) {
    for (const auto& i : integrators) {
      CommandOptions o = options;
      o.method = m;
      for (const auto& rung :
           variantOverrides.empty() ? std::vector<std::string>{ladder.front()} : ladder) {
        o.overrides = overridesFor(i, rung);
        checkScene(o);
      }
    }
  }
  const std::filesystem::path out = options.outDir;
  std::filesystem::create_directories(out / "bench-runs");
  const std::string stem = std::filesystem::path(options.scene).stem().string();
  // One copy per scene: `make bench` runs two scenes' ladders at once into the same folder, and
  // a copy that the other is running cannot be overwritten ("Text file busy").
  useProgramCopy(out / "bench-runs" / ("program-" + stem));
  const std::filesystem::path csv = out / (stem + "-bench.csv");
  const std::string sceneSha256 = fileSha256(options.scene);
  const std::filesystem::path partial = csv.string() + ".partial";
  std::ofstream f(partial);
  if (!f) throw InputError("--out: cannot write " + csv.string());
  const std::string header =
      "scene,method,integrator,ladder_key,ladder_value,status,particles,steps,rhs_evals,"
      "wall_median_s,wall_min_s,repeats,peak_rss_mb,L1_rho,mean_rho,updates,dE_rel,"
      "shock_radius_err,peak_rho,message,overrides,scene_sha256,pecm_version,build_flags,ranks";
  f << header << "\n";
  if (options.append && std::filesystem::exists(csv)) {  // keep the earlier rows
    std::ifstream old(csv);
    std::string line;
    if (!std::getline(old, line) || line != header) {
      throw InputError("--append: " + csv.string() +
                       " is not a pecm bench table with this version's columns (" + header +
                       "); write to another --out or without --append");
    }
    while (std::getline(old, line)) f << line << "\n";
  }
  for (const auto& m : options.methods) {
    for (const auto& i : integrators) {
      for (const auto& value : ladder) {
        double firstMedian = 0.0;
        for (const int ranks : rankCounts) {
          const std::string label = ranks > 0 ? "-r" + std::to_string(ranks) : "";
          std::vector<std::string> args = {
              options.scene, "--method", m, "--quiet", "--out", (out / "bench-runs").string()};
          args.insert(args.end(),
                      {"--threads", std::to_string(options.threads > 0 ? options.threads : 1)});
          for (const auto& s : overridesFor(i, value)) args.insert(args.end(), {"--set", s});
          std::vector<double> walls;
          ChildRun last;
          for (long r = 0; r < options.repeat; ++r) {
            if (options.interrupt && *options.interrupt) {
              throw InterruptedError("pecm bench: stopped by signal " +
                                         std::to_string(*options.interrupt) +
                                         "; the table is partial",
                                     *options.interrupt);
            }
            last = runChild(args, out / "bench-runs" / (stem + "-" + m + "-" + i + label + ".log"),
                            0.0, ranks);
            if (last.status != 0) break;
            walls.push_back(last.wall);
          }
          std::sort(walls.begin(), walls.end());
          const bool ok = last.status == 0 && !walls.empty();
          const double median = ok ? walls[walls.size() / 2] : 0.0;
          std::string scaling;
          if (ok && ranks > 0 && firstMedian > 0.0) {
            char buf[64];
            std::snprintf(buf, sizeof buf, ", speed-up %.2fx over %d rank(s)", firstMedian / median,
                          rankCounts.front());
            scaling = buf;
          }
          if (ok && ranks == rankCounts.front()) firstMedian = median;
          std::printf("  %-16s %-26s %s%s%-8s %s%s\n", m.c_str(), i.c_str(), ladderKey.c_str(),
                      ladderKey.empty() ? "" : "=", value.c_str(),
                      ranks > 0 ? ("ranks " + std::to_string(ranks) + " ").c_str() : "",
                      ok ? ("median " + std::to_string(median) + " s, L1_rho " +
                            last.field("L1_rho") + ", mean_rho " + last.field("mean_rho") + scaling)
                               .c_str()
                         : ("stopped: " + last.lastError).c_str());
          std::fflush(stdout);
          writeRow(f, stem, m, i, ladderKey, value, ok, last, walls, median, sceneSha256,
                   overridesFor(i, value), ranks > 0 ? ranks : 1, options.tag);
        }
      }
    }
  }
  f.close();
  if (!f) throw InputError("--out: write failed for " + csv.string());
  std::filesystem::rename(partial, csv);
  std::printf("  wrote %s\n", csv.c_str());
  runPlotScript("plot_bench.py", csv.string());
  return 0;
}

}  // namespace pecm
