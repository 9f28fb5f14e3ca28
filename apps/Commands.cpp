#include "apps/Commands.hpp"

#include "framework/base/Parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "framework/base/Communicator.hpp"
#include "framework/base/Errors.hpp"
#include "framework/catalog/Catalog.hpp"
#include "framework/kernels/Kernels.hpp"
#include "framework/run/Restart.hpp"
#include "framework/run/Simulation.hpp"
#include "framework/time/ButcherTables.hpp"
#include "physics/PhysicsBuiltins.hpp"

namespace pecm {

namespace {

// A restart without a scene file rebuilds the run from the restart file's recorded effective
// scene (the earlier run's overrides are in it; new ones go on top). With or without a scene
// file, buffers keep the size the recorded run gave them (boundary.buffer_time), so a later
// run.t_end continues the same particles instead of being refused.
std::shared_ptr<SceneDocument> restartDocument(const CommandOptions& options,
                                               std::vector<std::string> overrides,
                                               std::filesystem::path& sceneDir) {
  const RecordedScene recorded = readRecordedScene(options.restart);
  if (options.scene.empty() && recorded.text.empty()) {
    throw InputError("--restart " + options.restart +
                     ": the file records no effective scene (it was written by an older pecm); "
                     "give the scene too: pecm run SCENE.toml --restart " +
                     options.restart);
  }
  auto load = [&](const std::vector<std::string>& set) {
    if (!options.scene.empty()) return SceneDocument::load(options.scene, set);
    auto doc =
        SceneDocument::fromString(recorded.text, options.restart + " (scene_effective)", set);
    doc->setStem(std::filesystem::path(options.restart).stem().string());
    doc->setOrigin(recorded.file, recorded.fileText);
    return doc;
  };
  auto document = load(overrides);
  sceneDir = std::filesystem::absolute(options.scene.empty() ? recorded.file : options.scene)
                 .parent_path();
  const auto boundary = document->root().optionalTable("boundary");
  if (recorded.bufferTime > 0.0 && !(boundary && boundary->has("buffer_time"))) {
    char assignment[64];
    std::snprintf(assignment, sizeof assignment, "boundary.buffer_time=%.17g", recorded.bufferTime);
    overrides.emplace_back(assignment);
    document = load(overrides);
  }
  return document;
}

}  // namespace

LoadedScene loadScene(const CommandOptions& options) {
  if (options.scene.empty() && options.restart.empty()) {
    throw InputError("no scene file given (pecm run SCENE.toml)");
  }
  std::vector<std::string> overrides;
  if (!options.method.empty()) overrides.push_back("run.method=\"" + options.method + "\"");
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  std::filesystem::path dir;
  std::shared_ptr<SceneDocument> document;
  if (options.restart.empty()) {
    document = SceneDocument::load(options.scene, overrides);
    dir = std::filesystem::absolute(options.scene).parent_path();
  } else {
    document = restartDocument(options, overrides, dir);
  }
  LoadedScene l;
  l.scene = std::make_unique<Scene>(Scene::parse(document));
  l.catalog = std::make_unique<Catalog>();
  registerBuiltins(*l.catalog);
  for (const auto& p : l.scene->plugins) {
    l.catalog->loadPlugin(p, dir, l.scene->root.location("plugins") + ": plugins");
  }
  return l;
}

namespace {

std::string formatSeconds(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return buf;
}

}  // namespace

int commandRun(const CommandOptions& options) {
  LoadedScene l = loadScene(options);
  RunOptions run;
  run.outDir = options.outDir;
  run.interrupt = options.interrupt;
  run.restartFile = options.restart;
  run.strict = options.strict;
  run.force = options.force;
  run.warn = [](const std::string& finding) {
    std::fprintf(stderr, "warning: %s\n", finding.c_str());
  };
  if (options.explain) {
    run.explain = [](const std::string& graph) {
      std::printf("%s", graph.c_str());
      std::fflush(stdout);
    };
  }
  auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  if (options.progress) {
    run.progress = [&](const Progress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - lastPrint < std::chrono::milliseconds(200) && p.t < p.tEnd) return;
      lastPrint = now;
      const double eta = p.t > 0 ? p.wallSeconds * (p.tEnd - p.t) / p.t : 0.0;
      std::fprintf(stderr, "\r  t = %.4e s (%5.1f%%)  step %ld  dt = %.3e s  ETA %s   ", p.t,
                   100.0 * p.t / p.tEnd, p.step, p.dt, formatSeconds(eta).c_str());
      std::fflush(stderr);
    };
  }
  RunSummary s = runScene(*l.scene, *l.catalog, run);
  if (options.progress) std::fprintf(stderr, "\r%*s\r", 78, "");

  const double massDrift = std::abs(s.final.mass - s.initial.mass) / s.initial.mass;
  const ErrorReport& r = s.report;
  std::string modules;
  for (const auto& m : s.modules) modules += (modules.empty() ? "" : ", ") + m;
  std::printf("scene %s: %zu particles, D = %d, %d thread(s), modules: %s\n",
              l.scene->document->file().c_str(), s.particles, l.scene->dimension, threadCount(),
              modules.c_str());
  std::printf("  %-8s %10s %10s %9s %12s %12s %14s %14s\n", "method", "steps", "rhs evals",
              "rejected", "wall [s]", "mass drift", "momentum drift", "energy drift");
  std::printf("  %-8s %10ld %10ld %9ld %12.3f %12.2e %14.2e %14.2e\n", s.method.c_str(), s.steps,
              s.rhsEvaluations, s.rejectedSteps, s.wallSeconds, massDrift, r.dPRel, r.dERel);
  std::printf("  time integration: %s", s.integrator.c_str());
  if (s.implicitEvaluations > 0) {
    std::printf("; %ld implicit-part evaluations, %ld GMRES iterations", s.implicitEvaluations,
                s.linearIterations);
  }
  std::printf("\n");
  std::string errors;
  const bool radial = r.haveExact && r.exact != "riemann";
  if (radial) {
    std::printf(
        "  errors at t = %.4g against the exact %s solution within r = %.4g "
        "(u: radial; L1n: / exact range):\n",
        r.time, r.exact == "noh" ? "Noh" : "Sedov", r.radial.measureRadius);
  } else if (r.haveExact) {
    std::printf("  errors at t = %.4g against the exact Riemann solution (L1n: / exact range):\n",
                r.time);
  }
  for (std::size_t k = 0; r.haveExact && k < kErrorFields.size(); ++k) {
    std::printf("    L1_%-4s %.4e   L1n_%-4s %.4e\n", kErrorFields[k], r.errors.l1[k],
                kErrorFields[k], r.errors.l1n[k]);
    char buf[64];
    std::snprintf(buf, sizeof buf, " L1_%s=%.4e", kErrorFields[k], r.errors.l1[k]);
    errors += buf;
  }
  bool allNaN = r.haveExact;
  for (double l1 : r.errors.l1) allNaN &= !std::isfinite(l1);
  if (allNaN) {
    std::printf("  note: every error is NaN: %s\n",
                r.errors.count == 0
                    ? "no particle lies where the errors are measured at the end (metrics.window "
                      "or metrics.radius, by default the initial domain): the particles left it, "
                      "or the window misses the domain"
                    : "the particles measured have no finite volume m / rho");
  }
  if (radial) {
    const RadialReport& q = r.radial;
    std::printf("    shock radius %.4f (exact %.4f, error %+.2f%%)\n", q.shockRadius,
                q.shockRadiusExact, 100.0 * (q.shockRadius / q.shockRadiusExact - 1.0));
    std::printf("    %s density %.4f (exact %.4f)   center density %.4f (exact %.4f)\n",
                r.exact == "noh" ? "post-shock" : "peak", q.plateauRho, q.plateauRhoExact,
                q.centerRho, q.centerRhoExact);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " shock_radius=%.5f shock_radius_exact=%.5f plateau_rho=%.4f center_rho=%.4f",
                  q.shockRadius, q.shockRadiusExact, q.plateauRho, q.centerRho);
    errors += buf;
    if (r.time > r.validUntil) {
      std::printf("  note: the shock reaches the measured ball's edge at t = %.4g, before t_end\n",
                  r.validUntil);
    }
  } else if (r.haveExact) {
    std::printf("    mean_rho %.4e (unweighted)   gap_max %.4f   overheat %.4e\n",
                r.errors.meanAbsRho, r.gapMax, r.overheat);
    char buf[128];
    std::snprintf(buf, sizeof buf, " mean_rho=%.4e gap_max=%.4f overheat=%.4e", r.errors.meanAbsRho,
                  r.gapMax, r.overheat);
    errors += buf;
    if (r.time > r.validUntil && !l.scene->boundaryIsBuffer(0)) {
      std::printf("  note: a wave reaches the domain ends at t = %.4g, before t_end\n",
                  r.validUntil);
    }
  } else if (r.interfaceParticles > 0) {
    std::string at;
    for (double c : r.interfaceGapFinalAt) {
      if (!std::isfinite(c)) continue;
      char coordinate[32];
      std::snprintf(coordinate, sizeof coordinate, "%s%.4g", at.empty() ? "" : ", ", c);
      at += coordinate;
    }
    std::printf(
        "  interface gap (nearest particle of the other matter / local spacing, %zu "
        "interface particles): max %.3f over the outputs, at the end max %.3f at x = (%s) m, "
        "mean %.3f\n",
        r.interfaceParticles, r.gapMax, r.interfaceGapFinal, at.c_str(), r.interfaceGapMean);
    char buf[128];
    std::snprintf(buf, sizeof buf, " gap_max=%.4f interface_gap_mean=%.4f", r.gapMax,
                  r.interfaceGapMean);
    errors += buf;
  }
  if (!r.haveExact && !s.exactFailure.empty()) {
    std::printf("  no exact solution: %s\n", s.exactFailure.c_str());
  }
  for (const std::string& line : s.moduleReports) std::printf("  module %s\n", line.c_str());
  if (s.implicitEvaluations > 0 && s.steps > 0) {
    std::printf(
        "  note: the implicit part took %ld evaluations and %ld GMRES iterations for %ld steps "
        "of %.3e s on average; where its module's explicit stable step (above) is within a few "
        "times of that, integration = \"explicit\" is faster (docs/multiphysics.md, "
        "\"Implicit or explicit\")\n",
        s.implicitEvaluations, s.linearIterations, s.steps,
        s.endTime / static_cast<double>(s.steps));
  }
  std::string ranks;
  if (s.ranks > 1) {
    std::printf(
        "  ranks: %d (Zoltan RCB), %ld migrations, %ld new partitions; at the last neighbour "
        "rebuild %ld remote "
        "ghosts on all ranks (%.1f%% of the particles), up to %ld neighbour ranks each; "
        "%.1f halo exchanges per right-hand side, %.3g MB sent per right-hand side; a rank "
        "spent up to %.2f s in exchanges and waited up to %.2f s for the others at the ends "
        "of sections\n",
        s.ranks, s.migrations, s.rebalances, s.haloParticles,
        100.0 * static_cast<double>(s.haloParticles) / static_cast<double>(s.particles),
        s.haloNeighbours,
        static_cast<double>(s.haloExchanges) / static_cast<double>(std::max(1L, s.rhsEvaluations)),
        s.haloBytes / 1e6 / static_cast<double>(std::max(1L, s.rhsEvaluations)), s.exchangeSeconds,
        s.settleSeconds);
    ranks = " ranks=" + std::to_string(s.ranks) + " migrations=" + std::to_string(s.migrations) +
            " rebalances=" + std::to_string(s.rebalances) +
            " halo=" + std::to_string(s.haloParticles);
  }
  if (!s.h5File.empty()) {
    std::printf("  wrote %s and %s\n", s.h5File.c_str(), s.xdmfFile.c_str());
  }
  std::printf(
      "result: method=%s steps=%ld wall_s=%.4f%s dE_rel=%.3e dP_rel=%.3e mass_drift=%.3e "
      "particles=%zu rhs_evals=%ld updates=%ld neighbor_builds=%ld neighbor_lists=%ld "
      "integrator_bytes_per_particle=%.0f "
      "inversion_steps=%ld inversion_depth=%.3e threads=%d%s%s\n",
      s.method.c_str(), s.steps, s.wallSeconds, errors.c_str(), r.dERel, r.dPRel, massDrift,
      s.particles, s.rhsEvaluations, s.particleUpdates, s.neighborBuilds, s.neighborLists,
      8.0 * static_cast<double>(s.integratorReals) / static_cast<double>(s.particles),
      s.orderInversionSteps, s.deepestInversion, threadCount(),
      s.implicitEvaluations > 0 ? (" implicit_evals=" + std::to_string(s.implicitEvaluations) +
                                   " linear_iters=" + std::to_string(s.linearIterations))
                                      .c_str()
                                : "",
      ranks.c_str());
  return 0;
}

std::string joinOverrides(const std::vector<std::string>& overrides) {
  std::string text;
  for (const auto& o : overrides) text += (text.empty() ? "" : "; ") + o;
  return text;
}

std::string csvQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t b = 0; b < list.size();) {
    const std::size_t e = std::min(list.find(',', b), list.size());
    if (e > b) out.push_back(list.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

LoadedScene checkScene(const CommandOptions& options, RunSummary* summary) {
  LoadedScene l = loadScene(options);
  RunOptions run;
  run.writeOutput = false;
  run.strict = options.strict;
  const RunSummary s = runScene(*l.scene, *l.catalog, run, /*run=*/false);
  if (summary) *summary = s;
  return l;
}

void runPlotScript(const std::string& script, const std::string& argument) {
  const std::string python = "/usr/bin/python3";
  if (!std::filesystem::exists(python) ||
      std::system((python + " -c 'import matplotlib, h5py, numpy' >/dev/null 2>&1").c_str()) != 0) {
    std::printf(
        "  no figure: %s with matplotlib, h5py and numpy is not available (Debian "
        "packages python3-matplotlib python3-h5py python3-numpy)\n",
        python.c_str());
    return;
  }
  const std::string command =
      python + " " + std::string(PECM_APPS_DIR) + "/" + script + " " + argument;
  std::fflush(stdout);
  if (std::system(command.c_str()) != 0) {
    std::printf("  the figure failed: %s\n", command.c_str());
  }
}

int commandCheck(const CommandOptions& options) {
  RunSummary s;
  const LoadedScene l = checkScene(options, &s);
  std::printf("%s: ok (D = %d, method %s, %zu matter tables)\n  run time: %s\n",
              l.scene->document->file().c_str(), l.scene->dimension, l.scene->method.c_str(),
              l.scene->matters.size(), s.estimate.c_str());
  for (const auto& w : s.warnings) std::printf("warning: %s\n", w.c_str());
  if (!s.warnings.empty()) {
    std::printf("%zu warning(s); pecm check --strict makes them errors\n", s.warnings.size());
  }
  return 0;
}

int commandExact(const CommandOptions& options) {
  if (options.time < 0.0) throw InputError("pecm exact: give the time with --t T (T >= 0)");
  if (!options.outGiven) throw InputError("pecm exact: give the output file with --out FILE.csv");
  if (options.samples < 2) {
    throw InputError("pecm exact: --n must be at least 2 (got " + std::to_string(options.samples) +
                     ")");
  }
  LoadedScene l = loadScene(options);
  writeExactCsv(l, options.scene, options.time, options.samples, options.outDir);
  return 0;
}

namespace {

// Writes n samples of the scene's exact solution at t: x over the domain of a Riemann problem
// (1D, or planar in 2D/3D), r over [0, measured radius] of a radial one (u radial).
template <int D>
void writeExactSamples(const LoadedScene& l, const std::string& sceneName, double t, long n,
                       const std::filesystem::path& out) {
  Simulation<D> simulation(*l.scene, *l.catalog);  // (collective under mpirun)
  if (Communicator::world().rank() != 0) return;   // rank 0 writes
  if (!simulation.exactFailure().empty()) {
    throw InputError(sceneName + ": no exact solution: " + simulation.exactFailure());
  }
  const auto& riemann = simulation.riemannProblem();
  const auto& radial = simulation.radialProblem();
  if (!riemann && !radial) {
    throw InputError(
        sceneName +
        ": no exact solution: not a two-state Riemann problem (two substantial "
        "matters whose regions touch, planar in 2D/3D) nor a radial one (Noh: one "
        "gamma-law matter with an inward radial velocity; Sedov: one with a hot spot)");
  }
  double lo = 0.0, hi = 0.0;
  if (riemann) {
    std::printf("%s", riemann->describe().c_str());
    if (t > riemann->validUntil())
      std::printf("  note: at t = %.4g a wave has left the domain\n", t);
    lo = riemann->lo();
    hi = riemann->hi();
  } else {
    std::printf("%s\n", radial->describe().c_str());
    if (t > radial->validUntil()) {
      std::printf("  note: at t = %.4g the shock is past the measured radius\n", t);
    }
    hi = radial->measureRadius(t);
  }
  const std::filesystem::path partial = out.string() + ".partial";
  {
    std::FILE* f = std::fopen(partial.c_str(), "w");
    if (!f) throw InputError("--out " + out.string() + ": cannot write this file");
    std::fprintf(f, "%s,rho,u,p,e\n", riemann ? "x" : "r");
    for (long k = 0; k < n; ++k) {
      const double x = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(n - 1);
      // Sedov's e diverges at r = 0: its first sample is 1e-6 of the radius out.
      const FluidState q = riemann ? riemann->at(x, t) : radial->at(std::max(x, 1e-6 * hi), t);
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g\n", x, q.rho, q.u, q.p, q.e);
    }
    if (std::fclose(f) != 0) throw InputError("--out " + out.string() + ": write failed");
  }
  std::filesystem::rename(partial, out);
  std::printf("wrote %ld samples at t = %.6g to %s\n", n, t, out.c_str());
}

}  // namespace

void writeExactCsv(const LoadedScene& l, const std::string& sceneName, double t, long n,
                   const std::filesystem::path& out) {
  switch (l.scene->dimension) {
    case 1:
      return writeExactSamples<1>(l, sceneName, t, n, out);
    case 2:
      return writeExactSamples<2>(l, sceneName, t, n, out);
    default:
      return writeExactSamples<3>(l, sceneName, t, n, out);
  }
}

int commandKeys(const CommandOptions& options) {
  Catalog catalog;
  registerBuiltins(catalog);
  for (const auto& p : options.plugins) {
    catalog.loadPlugin(p, std::filesystem::current_path(), "--plugin");
  }
  if (options.markdown) {
    std::printf("%s", catalog.keys().markdown().c_str());
    return 0;
  }
  const std::string table = referenceTable(options.scene);
  if (catalog.keys().tables(table).empty()) {
    std::vector<std::string> names;
    for (const KeyInfo& k : catalog.keys().all()) {
      if (std::find(names.begin(), names.end(), k.table) == names.end()) names.push_back(k.table);
    }
    const std::string near = closestMatch(table, names);
    throw InputError("pecm keys: no table '" + options.scene + "'" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?") +
                     " Tables: " + joinOverrides(names));
  }
  std::printf("%s", catalog.keys().text(table).c_str());
  return 0;
}

int commandList(const CommandOptions& options) {
  std::unique_ptr<Catalog> catalog;
  if (!options.scene.empty()) {
    catalog = std::move(loadScene(options).catalog);
  } else {
    catalog = std::make_unique<Catalog>();
    registerBuiltins(*catalog);
  }
  for (const auto& p : options.plugins) {
    catalog->loadPlugin(p, std::filesystem::current_path(), "--plugin");
  }
  auto section = [](const auto& registry, const char* title) {
    std::printf("%s:\n", title);
    for (const auto* e : registry.entries()) {
      std::printf("  %-24s %s%s\n", e->name.c_str(), e->description.c_str(),
                  e->origin == "built-in" ? "" : (" [" + e->origin + "]").c_str());
    }
  };
  section(catalog->matterClasses(), "matter classes");
  section(catalog->eos(), "equations of state");
  section(catalog->strengthModels(), "strength models");
  section(catalog->methods(), "methods");
  section(catalog->modules(), "physics modules");
  section(catalog->boundaries(), "boundaries");
  std::printf("kernels:\n");
  for (const auto& k : kernelNames()) std::printf("  %s\n", k.c_str());
  std::printf("integrator tables:\n");
  for (const auto& t : butcherTableNames()) std::printf("  %s\n", t.c_str());
  std::printf("plugins loaded:%s\n", catalog->plugins().empty() ? " none" : "");
  for (const auto& p : catalog->plugins()) {
    std::printf("  %s\n", p.file.c_str());
    for (const auto& r : p.registered) std::printf("    %s\n", r.c_str());
  }
  return 0;
}

}  // namespace pecm
