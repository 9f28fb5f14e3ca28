#pragma once
// The run behind the Python class pecm.Simulation (docs/python.md): a scene loaded as
// `pecm run` loads it (SceneDocument::load with the overrides, Scene::parse, the catalog's
// built-ins and plugins), built into a Simulation<D> of its dimension, run once to run.t_end
// by Simulation::run, the code path of the command line. Knows nothing of Python: the module
// (PecmModule.cpp) converts, releases the GIL and polls for Ctrl-C through `stopRequested`.
#include <atomic>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/catalog/Catalog.hpp"
#include "framework/run/Simulation.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm::python {

// Copies of the real particles' fields, named as in the HDF5 snapshots; x and v particle-major
// (n x dimension).
struct FieldCopy {
  std::size_t n = 0;
  int dimension = 1;
  std::vector<double> x, v, rho, e, p, c, h, m;
  std::vector<std::int32_t> matter;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> region;  // 0 the domain, 1 a buffer
};

// A Simulation<D> of any D behind one interface.
class Runner {
 public:
  virtual ~Runner() = default;
  virtual RunSummary run(const RunOptions& options) = 0;
  // Where the fields are read (see PySimulation::fields).
  // p and c always from each matter's EOS, as an output derives them (a run without output
  // files does not derive them when it stops).
  enum class Moment {
    Built,  // before the run: rho the state's (no summation yet)
    Run,    // during or after the run: rho as a snapshot holds it (the summation, if any)
  };
  virtual FieldCopy fields(Moment moment) const = 0;
  // The plausibility findings of `pecm check` (framework/run/Plausibility.hpp).
  virtual std::vector<std::string> warnings() const = 0;
};

class PySimulation {
 public:
  // The scene file with `--set` overrides, a method (empty: the scene's) and plugins loaded
  // after the scene's (relative names from the working directory, then PECM_PLUGIN_PATH and the
  // build's plugin directory). Throws InputError on bad input, as `pecm check` does.
  PySimulation(const std::filesystem::path& scene, const std::vector<std::string>& overrides,
               const std::string& method, const std::vector<std::string>& plugins);
  ~PySimulation();

  // Runs to run.t_end once; writes OUTDIR/<stem>.h5 and .xdmf when outDir is not empty.
  // stopRequested (may be empty) is called about five times a second between steps; when it
  // returns true the run stops after that step as on SIGINT (InterruptedError).
  void run(const std::filesystem::path& outDir, const std::function<bool()>& stopRequested);

  // "built", "running", "complete", "aborted" (UnstableError), "interrupted" or "failed".
  std::string status() const;
  double time() const { return time_.load(); }
  long steps() const { return steps_.load(); }
  int dimension() const { return scene_->dimension; }
  const std::string& method() const { return scene_->method; }
  const std::string& exactSolution() const { return exactSolution_; }
  // The plausibility warnings `pecm run` prints before it starts (each naming its key).
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The particles' current fields: as built before run() (before a density summation or
  // summation_start adjusts them, so not always snapshot 0), at t_end after it (the last
  // snapshot's values), or where an aborted or interrupted run stopped.
  FieldCopy fields() const;
  // The numbers `pecm run` reports: the attributes of the output's /errors group and the
  // numbers of its `result:` line, by the same names. Throws unless the run is complete.
  std::vector<std::pair<std::string, double>> metrics() const;

 private:
  enum class State { Built, Running, Complete, Aborted, Interrupted, Failed };
  std::unique_ptr<Catalog> catalog_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Runner> runner_;
  std::atomic<State> state_{State::Built};
  std::atomic<double> time_{0.0};
  std::atomic<long> steps_{0};
  volatile std::sig_atomic_t stop_ = 0;
  RunSummary summary_;
  // The fields at t_end as the last snapshot holds them: taken when the step loop reaches
  // t_end, before the snapshot, since a summation that solves h (sph-gradh, gsph) solves it
  // again after every snapshot.
  std::optional<FieldCopy> final_;
  std::string exactSolution_ = "none";
  std::vector<std::string> warnings_;
};

}  // namespace pecm::python
