// pecm compare SCENE --methods LIST [--set ...] [--out DIR]: the scene once per method, on the
// same particles and everything else, one row per method in DIR/<scene>-compare.csv and .md,
// the runs' snapshots in DIR/<scene>-<method>.h5, the exact solution (1D two-state scenes) in
// DIR/<scene>-exact.csv, and the figure DIR/<scene>-compare.png drawn by apps/plot_compare.py.
// Every method name is checked before anything runs; a method whose run goes unstable gets a
// row that says where and why it stopped. Under mpirun every method runs on the ranks and rank 0
// writes the tables (their ranks column and title say how many).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "apps/Commands.hpp"
#include "framework/base/Communicator.hpp"
#include "framework/base/Errors.hpp"
#include "framework/run/Provenance.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

namespace {

struct CompareRow {
  std::string method;
  bool completed = false;
  std::string message;  // why the run stopped
  RunSummary summary;
};

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6e", v);
  return buf;
}

void writeCsv(const std::filesystem::path& path, const std::vector<CompareRow>& rows,
              const Provenance& provenance) {
  const std::filesystem::path partial = path.string() + ".partial";
  std::ofstream f(partial);
  if (!f) throw InputError("--out: cannot write " + path.string());
  f << "method,status,end_time";
  for (const char* q : kErrorFields) f << ",L1_" << q;
  for (const char* q : kErrorFields) f << ",L1n_" << q;
  f << ",mean_rho,gap_max,overheat,dE_rel,dP_rel,steps,rhs_evals,rejected_steps,wall_s,message,"
       "overrides,scene_sha256,pecm_version,ranks\n";
  for (const auto& r : rows) {
    const RunSummary& s = r.summary;
    const ErrorReport& e = s.report;
    f << r.method << "," << (r.completed ? "completed" : "stopped") << ","
      << (r.completed ? number(s.endTime) : "");
    for (std::size_t k = 0; k < kErrorFields.size(); ++k)
      f << "," << (r.completed && e.haveExact ? number(e.errors.l1[k]) : "");
    for (std::size_t k = 0; k < kErrorFields.size(); ++k)
      f << "," << (r.completed && e.haveExact ? number(e.errors.l1n[k]) : "");
    f << "," << (r.completed && e.haveExact ? number(e.errors.meanAbsRho) : "");
    if (r.completed) {
      f << "," << (e.haveExact ? number(e.gapMax) : "") << ","
        << (e.haveExact ? number(e.overheat) : "") << "," << number(e.dERel) << ","
        << number(e.dPRel) << "," << s.steps << "," << s.rhsEvaluations << "," << s.rejectedSteps
        << "," << number(s.wallSeconds) << ",";
    } else {
      f << ",,,,,,,,,";
    }
    f << csvQuote(r.message) << "," << csvQuote(provenance.overridesText()) << ","
      << provenance.sceneSha256 << "," << csvQuote(provenance.version) << ","
      << Communicator::world().size() << "\n";
  }
  f.close();
  if (!f) throw InputError("--out: write failed for " + path.string());
  std::filesystem::rename(partial, path);
}

std::string cell(double v, const char* format = "%.3g") {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void writeMarkdown(const std::filesystem::path& path, const std::string& title,
                   const std::vector<CompareRow>& rows, const Provenance& provenance) {
  const std::filesystem::path partial = path.string() + ".partial";
  std::ofstream f(partial);
  if (!f) throw InputError("--out: cannot write " + path.string());
  f << "### " << title << "\n\n"
    << "| method | L1 rho | L1 u | L1 p | L1 e | L1n rho | gap_max | overheat | dE_rel | dP_rel "
       "| steps | rhs evals | wall [s] |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    f << "| " << r.method << " | ";
    if (!r.completed) {
      f << "stopped (below) | - | - | - | - | - | - | - | - | - | - | - |\n";
      continue;
    }
    const RunSummary& s = r.summary;
    const ErrorReport& e = s.report;
    for (std::size_t k = 0; k < kErrorFields.size(); ++k)
      f << (e.haveExact ? cell(e.errors.l1[k]) : "-") << " | ";
    f << (e.haveExact ? cell(e.errors.l1n[0]) : "-") << " | "
      << (e.haveExact ? cell(e.gapMax, "%.3f") : "-") << " | "
      << (e.haveExact ? cell(e.overheat) : "-") << " | " << cell(e.dERel, "%.2e") << " | "
      << cell(e.dPRel, "%.2e") << " | " << s.steps << " | " << s.rhsEvaluations << " | "
      << cell(s.wallSeconds, "%.2f") << " |\n";
  }
  bool first = true;
  for (const auto& r : rows) {
    if (r.completed) continue;
    f << (first ? "\nStopped before t_end (exit 3):\n" : "") << "- " << r.method << ": "
      << r.message << "\n";
    first = false;
  }
  // How the table was made: every method ran this scene with run.method set to its own.
  f << "\n#### Provenance\n\n```\n"
    << provenance.summary() << "```\n\nThe effective scene (run.method set per row):\n\n```toml\n"
    << provenance.effectiveScene << "```\n";
  f.close();
  if (!f) throw InputError("--out: write failed for " + path.string());
  std::filesystem::rename(partial, path);
}

}  // namespace

int commandCompare(const CommandOptions& options) {
  if (options.methods.empty()) {
    throw InputError("pecm compare: give the methods with --methods sph,pecm,...");
  }
  // Check the scene with every method before anything runs or is written.
  std::set<std::string> warned;
  for (const auto& m : options.methods) {
    CommandOptions o = options;
    o.method = m;
    RunSummary check;
    checkScene(o, &check);
    for (const auto& w : check.warnings) {
      if (warned.insert(w).second) std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
  }
  const std::filesystem::path dir = options.outDir;
  const Communicator& comm = Communicator::world();
  const bool writer = comm.rank() == 0;
  if (writer) std::filesystem::create_directories(dir);
  std::string stem;
  std::vector<CompareRow> rows;
  Provenance provenance;
  double tEnd = 0.0;
  int dimension = 1;
  std::string title;
  for (const auto& m : options.methods) {
    CommandOptions o = options;
    o.method = m;
    LoadedScene l = loadScene(o);
    stem = l.scene->stem();
    tEnd = l.scene->tEnd;
    if (rows.empty()) {
      LoadedScene plain = loadScene(options);  // the overrides without --method
      provenance = provenanceOf(*plain.scene, *plain.catalog);
      for (const auto& name : options.methods) {
        provenance.method += (provenance.method.empty() ? "" : ", ") + name;
      }
      title = options.scene + " (t_end = " + cell(tEnd, "%.4g") +
              " s, dx = " + cell(l.scene->dx, "%.4g") + " m" +
              (options.overrides.empty() ? "" : ", " + joinOverrides(options.overrides)) +
              (comm.size() > 1 ? ", " + std::to_string(comm.size()) + " ranks" : "") + ")";
    }
    dimension = l.scene->dimension;
    RunOptions run;
    run.outDir = dir;
    run.outStem = stem + "-" + m;
    run.interrupt = options.interrupt;
    run.force = options.force;
    CompareRow row;
    row.method = m;
    std::printf("%-16s ", m.c_str());
    std::fflush(stdout);
    try {
      row.summary = runScene(*l.scene, *l.catalog, run);
      row.completed = true;
      const ErrorReport& e = row.summary.report;
      std::printf("steps %-7ld wall %8.2f s", row.summary.steps, row.summary.wallSeconds);
      if (e.haveExact) std::printf("  L1 rho %.4e  gap_max %.4f", e.errors.l1[0], e.gapMax);
      std::printf("\n");
    } catch (const UnstableError& e) {
      row.message = e.what();
      std::printf("stopped: %s\n", row.message.c_str());
    }
    rows.push_back(std::move(row));
  }
  const std::filesystem::path csv = dir / (stem + "-compare.csv");
  if (writer) {
    writeCsv(csv, rows, provenance);
    writeMarkdown(dir / (stem + "-compare.md"), title, rows, provenance);
    std::printf("wrote %s and %s\n", csv.c_str(), (dir / (stem + "-compare.md")).c_str());
  }
  if (dimension == 1) {
    try {
      // (Every rank builds the scene; rank 0 writes.)
      writeExactCsv(loadScene(options), options.scene, tEnd, 4001, dir / (stem + "-exact.csv"));
    } catch (const InputError& e) {
      std::printf("  no exact solution: %s\n", e.what());
    }
    if (writer) runPlotScript("plot_compare.py", csv.string());
  }
  return 0;
}

}  // namespace pecm
