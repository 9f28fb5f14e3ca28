#pragma once
// The framework-level settings of a scene ([run], [discretization], [integrator], [output],
// [boundary], plugins), the [[matter]] tables, which the matter classes read themselves, and
// the [[module]] tables (a physics module by its registered `type`, e.g. "heat-conduction",
// with its own keys), which the modules read themselves.
//
//   plugins = ["libpecm_stiffened_gas.so"]     # optional
//   [run]            t_end = 5.0e-5   method = "sph"   dimension = 1
//   [discretization] dx = 5.0e-4  h_over_dx = 1.5  kernel = "cubic_spline"
//                    (or n_left = 800: dx = the x length of the leftmost matter's region / 800)
//                    max_particles = 100000000   # a scene that would make more is bad input
//                    smoothing = "fixed"     # or "density": h_i = h_over_dx (m_i/rho_i)^(1/D)
//                    max_h_over_dx = 6.0     # caps that h at 6 dx (no cap by default)
//                    density = "continuity"  # or "summation": rho_i = sum_j m_j W_ij
//                    summation_start = "energy"  # or "pressure": under summation, e_i from
//                                            # the scene's p and the summed initial density;
//                                            # or "mass": m_i scaled to the scene's density
//                    (a method may presuppose some of these: sph-gradh takes "summation"
//                    and "density" as its defaults and refuses others; gsph "summation",
//                    "density" and refuses others, and starts from "mass" by default)
//                    lattice = "cubic"       # or "hexagonal" (2D triangular, 3D fcc)
//   [integrator]     type = "arkode_erk"  table = "ssprk3"  cfl = 0.5  step = "cfl"
//                    (type "leapfrog": one right-hand side per step; "leapfrog-bins": each
//                    particle on its own power-of-two step, BinnedLeapfrogIntegrator.hpp)
//                    (step = "adaptive": ARKODE error control, rtol, atol; cfl caps the step)
//   [output]         every = 5.0e-6        # time between snapshots (default t_end / 10)
//                    checkpoint_every = 5e-5 # full snapshots (restart points), a multiple
//                                            # of every (default: every snapshot)
//                    fields = ["p", "e"]     # what the other snapshots hold besides x, id,
//                                            # matter, m and rho
//   [boundary]       x = "buffer"          # or ["wall", "buffer"]; y, z in 2D/3D
//                    buffer_safety = 1.25
//                    buffer_time = 1e-4      # the time the buffers are sized for (t_end);
//                                            # a restart to a later t_end keeps the old one
//   [guards]         particle_order = true   # stop when 1D particles pass each other by
//                    order_tolerance = 0.5   # more than this many smoothing lengths
//                    dt_collapse = 1e-6      # stop when the stable step falls below this
//                                            # fraction of the first one
//   [metrics]        window = [0.5, 1.5]   # x range the errors are measured over (default:
//                                          # the whole initial domain)
//                    radius = 0.5          # radial problems (Noh, Sedov): the ball about the
//                                          # center the errors are measured over
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

struct IntegratorSettings {
  std::string type = "arkode_erk";            // or "leapfrog", "leapfrog-bins" (individual steps)
  std::string typeWhere = "integrator.type";  // file:line:column: key, for its errors
  std::string table = "ssprk3";
  std::string tableWhere = "integrator.table";  // file:line:column: key, for its errors
  double cfl = 0.5;                             // tau of the paper: fraction of the stable step
  std::string cflWhere = "integrator.cfl";      // its bound depends on the table (checkCfl)
  std::string step = "cfl";                     // "cfl": fixed step cfl * stable step; "adaptive"
  double rtol = 1e-4;
  double atol = 1e-8;
  long maxSteps = 50'000'000;
};

// Per-step checks of a run (RunGuards, docs/stability.md).
struct GuardSettings {
  bool particleOrder = true;
  double orderTolerance = 0.5;
  double collapse = 1e-6;
};

// eta = h_over_dx where a scene does not set it (docs/decisions.md, "The default eta"): 1.5 in
// 1D and 2D (the paper's h0 = 1.5 dx); in 3D 1.0 for the SPH family (sph, sph-gradh, gsph,
// pecm, pecm-consistent: the smaller eta is as accurate or more on 3D Sedov and Noh, at half
// the cost), 1.5 for the corrected kernels (rkpm, cspm, msph, crksph), whose moment matrices
// want the neighbours (docs/multid.md).
double defaultHOverDx(const std::string& method, int dimension);

struct Scene {
  Scene(std::shared_ptr<SceneDocument> doc, SceneNode rootNode)
      : document(std::move(doc)), root(std::move(rootNode)) {}
  std::shared_ptr<SceneDocument> document;
  SceneNode root;
  double tEnd = 0.0;
  std::string method;
  int dimension = 1;
  double rebalance = 0.0;  // [run] rebalance: the imbalance past which ranks partition again
  double dx = 0.0;
  double hOverDx = 1.5;
  bool hOverDxDefault = false;      // h_over_dx absent: defaultHOverDx
  long maxParticles = 100'000'000;  // [discretization] max_particles: more is bad input
  std::string kernel = "cubic_spline";
  IntegratorSettings integrator;
  GuardSettings guards;
  double outputEvery = 0.0;
  long checkpointRatio = 1;               // [output] checkpoint_every / every
  std::vector<std::string> outputFields;  // [output] fields of the other snapshots (empty: all)
  std::array<std::array<std::string, 2>, 3> boundary;  // [axis][side]
  double bufferSafety = 1.25;  // buffer width factor on the distance a signal travels
  double bufferTime = 0.0;     // [boundary] buffer_time: the time buffers are sized for (t_end)
  std::vector<std::string> plugins;
  std::vector<SceneNode> matters;
  std::vector<SceneNode> modules;  // [[module]] tables: modules the scene adds by `type`
  std::optional<std::array<double, 2>> metricsWindow;
  double metricsRadius = 0.0;  // 0: the radial problem's default

  // Reads and validates the framework-level keys (matter tables are validated when built).
  static Scene parse(std::shared_ptr<SceneDocument> document);
  std::string stem() const;
  bool boundaryIsBuffer(int axis) const {
    return boundary[axis][0] == "buffer" && boundary[axis][1] == "buffer";
  }
};

}  // namespace pecm
