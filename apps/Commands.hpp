#pragma once
// The pecm subcommands. Each returns the process exit code; bad input throws InputError.
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "framework/catalog/Catalog.hpp"
#include "framework/run/Simulation.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm {

struct CommandOptions {
  std::string scene;
  std::string restart;  // pecm run --restart FILE.h5
  std::string method;
  std::string outDir = "results";
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  bool outGiven = false;                 // --out was on the command line
  double time = -1.0;                    // pecm exact --t
  long samples = 1000;                   // pecm exact --n
  std::vector<std::string> methods;      // pecm compare / bench --methods
  std::vector<std::string> integrators;  // pecm bench --integrators
  std::string ladder;                    // pecm bench --ladder KEY=V1,V2,...
  std::vector<std::string> variants;     // pecm bench --variant NAME:KEY=V[;KEY=V]...
  long repeat = 3;                       // pecm bench --repeat
  bool append = false;                   // pecm bench --append
  std::string tag;                       // pecm bench --tag
  std::vector<int> ranks;                // pecm bench --ranks 1,2,4 (empty: no mpirun)
  std::string scenesList;                // pecm stress --scenes A.toml,B.toml
  std::vector<std::string> axes;         // pecm stress --axis KEY=V1,V2,...
  long jobs = 2;                         // pecm stress --jobs
  double timeout = 1800.0;               // pecm stress --timeout (s per run)
  long threads = 0;  // --threads: 0 = OMP_NUM_THREADS or all cores (bench, stress: 1 per run)
  bool quiet = false;
  bool explain = false;   // pecm run --explain: print the module graph first
  bool strict = false;    // --strict: the plausibility findings are errors
  bool markdown = false;  // pecm keys --markdown
  bool force = false;     // pecm run --force: replace another scene's output of the same name
  bool progress = false;
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

// A scene with the command line's overrides and its catalog (built-ins and the scene's plugins).
struct LoadedScene {
  std::unique_ptr<Catalog> catalog;
  std::unique_ptr<Scene> scene;
};
LoadedScene loadScene(const CommandOptions& options);

// Writes the exact Riemann solution of a 1D two-state scene at time t, n samples, to a CSV
// file (x,rho,u,p,e), atomically (a .partial file renamed). Throws InputError if the scene
// has none.
void writeExactCsv(const LoadedScene& l, const std::string& sceneName, double t, long n,
                   const std::filesystem::path& out);

// The items of a comma-separated list, empty items dropped.
std::vector<std::string> splitList(const std::string& list);

// The --set assignments joined by "; " (a table's overrides column).
std::string joinOverrides(const std::vector<std::string>& overrides);

// A CSV field in double quotes, inner quotes doubled.
std::string csvQuote(const std::string& s);

// Loads the scene and builds everything a run would, without running; throws on bad input.
// With a summary: the plausibility findings and the run-time estimate into it.
LoadedScene checkScene(const CommandOptions& options, RunSummary* summary = nullptr);

// Runs apps/<script> with Debian's Python and one argument, if it and matplotlib, h5py and
// numpy are there (otherwise says so).
void runPlotScript(const std::string& script, const std::string& argument);

int commandRun(const CommandOptions& options);
int commandCompare(const CommandOptions& options);
int commandBench(const CommandOptions& options);
int commandStress(const CommandOptions& options);
int commandCheck(const CommandOptions& options);
int commandList(const CommandOptions& options);
// pecm keys [TABLE] [--markdown]: the scene key reference, or one table's keys.
int commandKeys(const CommandOptions& options);
int commandExact(const CommandOptions& options);
// The EOS consistency of every matter of the scene (apps/CheckEosCommand.cpp): 0, or 3 when a
// check fails.
int commandCheckEos(const CommandOptions& options);

}  // namespace pecm
