// The compiled part of the pecm Python package (pecm._pecm, docs/python.md): the class
// Simulation over PySimulation, version(), the thread count, and the exceptions (bad input:
// pecm.InputError, a ValueError; an unstable run: pecm.UnstableError, a RuntimeError).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/run/Version.hpp"
#include "python/PecmSimulation.hpp"

namespace py = pybind11;

namespace {

using pecm::python::FieldCopy;
using pecm::python::PySimulation;

// A numpy array holding a copy of `values`, shaped (n) or (n, columns).
template <typename T>
py::array_t<T> toArray(const std::vector<T>& values, std::size_t n, int columns = 0) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)};
  if (columns > 0) shape.push_back(columns);
  py::array_t<T> a(shape);
  if (!values.empty()) std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(T));
  return a;
}

py::dict fieldsDict(const FieldCopy& f) {
  py::dict d;
  d["x"] = toArray(f.x, f.n, f.dimension);
  d["v"] = toArray(f.v, f.n, f.dimension);
  d["rho"] = toArray(f.rho, f.n);
  d["e"] = toArray(f.e, f.n);
  d["p"] = toArray(f.p, f.n);
  d["c"] = toArray(f.c, f.n);
  d["h"] = toArray(f.h, f.n);
  d["m"] = toArray(f.m, f.n);
  d["matter"] = toArray(f.matter, f.n);
  d["id"] = toArray(f.id, f.n);
  d["region"] = toArray(f.region, f.n);
  return d;
}

std::unique_ptr<PySimulation> makeSimulation(const std::filesystem::path& scene,
                                             const std::vector<std::string>& set,
                                             const std::optional<std::string>& method,
                                             const std::vector<std::string>& plugins) {
  py::gil_scoped_release release;
  return std::make_unique<PySimulation>(scene, set, method.value_or(""), plugins);
}

// Runs without the GIL; between steps (about five times a second) takes it to let Python
// handle a signal: Ctrl-C stops the run after its step, as SIGINT stops `pecm run`.
void run(PySimulation& simulation, const std::optional<std::filesystem::path>& out) {
  const auto stopRequested = [] {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() == 0) return false;
    PyErr_Clear();
    return true;
  };
  try {
    py::gil_scoped_release release;
    simulation.run(out.value_or(std::filesystem::path()), stopRequested);
  } catch (const pecm::InterruptedError& e) {
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    throw py::error_already_set();
  }
}

}  // namespace

PYBIND11_MODULE(_pecm, m) {
  m.doc() = "pecm: run scenes of the pecm meshfree framework from Python (docs/python.md)";

  py::register_exception<pecm::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<pecm::UnstableError>(m, "UnstableError", PyExc_RuntimeError);

  m.def(
      "version", [] { return std::string(pecm::programVersion()); },
      "The version and commit of the build, as `pecm --version` prints them after 'pecm '.");
  m.def(
      "build_flags", [] { return std::string(pecm::buildFlags()); },
      "The build type, the compiler and its flags (`pecm --version`, second line).");
  m.def(
      "threads", [] { return pecm::threadCount(); },
      "The threads of the particle loops (OMP_NUM_THREADS, else the cores).");
  m.def(
      "set_threads", [](int n) { pecm::setThreadCount(n); }, py::arg("n"),
      "Sets the threads of the particle loops (as `pecm run --threads N`; n <= 0: unchanged). "
      "The numbers are the same on any count.");

  py::class_<PySimulation>(m, "Simulation",
                           "A scene built as `pecm run` builds it, run once to run.t_end.")
      .def(py::init(&makeSimulation), py::arg("scene"), py::arg("set") = std::vector<std::string>{},
           py::arg("method") = py::none(), py::arg("plugins") = std::vector<std::string>{},
           "Loads SCENE.toml with the overrides `set` (\"KEY=VALUE\", as --set), the method "
           "(as --method) and extra plugins, and builds the run. Bad input raises "
           "pecm.InputError (a ValueError) with the message of `pecm check`.")
      .def("run", &run, py::arg("out") = py::none(),
           "Runs to run.t_end through the code path of `pecm run`; writes OUT/<stem>.h5 and "
           ".xdmf if out is given, no files otherwise. An unstable run raises "
           "pecm.UnstableError (a RuntimeError); Ctrl-C stops it after the current step "
           "(KeyboardInterrupt). A Simulation runs once.")
      .def(
          "fields", [](const PySimulation& s) { return fieldsDict(s.fields()); },
          "Copies of the particle fields as numpy arrays, named as in the HDF5 snapshots: "
          "x, v (N x D), rho, e, p, c, h, m, matter, id, region. After run(): the state at t_end, "
          "the "
          "last snapshot's values.")
      .def(
          "metrics",
          [](const PySimulation& s) {
            py::dict d;
            for (const auto& [key, value] : s.metrics()) d[py::str(key)] = value;
            return d;
          },
          "The numbers `pecm run` reports, as floats: the /errors attributes of its output "
          "(dE_rel, dP_rel, L1_rho, ..., gap_max) and the numbers of its `result:` line.")
      .def_property_readonly("time", &PySimulation::time, "The simulation time reached, s.")
      .def_property_readonly("steps", &PySimulation::steps, "The time steps taken.")
      .def_property_readonly("status", &PySimulation::status,
                             "built, running, complete, aborted, interrupted or failed.")
      .def_property_readonly("dimension", &PySimulation::dimension)
      .def_property_readonly("method", &PySimulation::method)
      .def_property_readonly("exact_solution", &PySimulation::exactSolution,
                             "riemann, noh, sedov or none (after a complete run).")
      .def_property_readonly("warnings", &PySimulation::warnings,
                             "The plausibility warnings of pecm check, each naming its key.");
}
