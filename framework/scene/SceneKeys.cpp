// The framework's own scene keys (docs/scene-reference.md): the top level, [run],
// [discretization], [integrator], [output], [boundary], [guards], [metrics], and the keys every
// substantial matter reads (framework/core/SubstantialMatter.cpp, Shape.cpp). Scene.cpp,
// framework/run/Simulation*.cpp and framework/core read them; the defaults here are theirs.
#include "framework/scene/KeyReference.hpp"

namespace pecm {

namespace {

void addTopLevelKeys(KeyReference& keys) {
  keys.add({
      {"", "plugins", "array of strings", "", "[]", "file names or paths",
       "shared libraries to load (scene folder, PECM_PLUGIN_PATH, build/lib/): docs/plugins.md",
       ""},
      {"", "run", "table", "", "required", "", "what to run: t_end, method, dimension", ""},
      {"", "discretization", "table", "", "required", "", "the particles: dx, h, kernel, density",
       ""},
      {"", "integrator", "table", "", "ARKODE SSP-RK3 at cfl 0.5", "", "the time integration", ""},
      {"", "output", "table", "", "10 snapshots", "", "snapshot cadence", ""},
      {"", "boundary", "table", "", "buffers on every axis", "", "the domain's faces", ""},
      {"", "guards", "table", "", "all on", "", "the per-step checks that stop a run", ""},
      {"", "metrics", "table", "", "the initial domain", "", "where errors are measured", ""},
      {"", "matter", "array of tables", "", "required", "at least one",
       "the matters ([[matter]]), each with its class's keys", ""},
      {"", "module", "array of tables", "", "none", "",
       "physics modules the scene adds ([[module]], by type)", ""},
  });
}

void addRunKeys(KeyReference& keys) {
  keys.add({
      {"run", "t_end", "number", "s", "required", "> 0", "the time the run ends at", ""},
      {"run", "method", "string", "", "\"sph\"", "pecm list: methods",
       "the discretization method (--method overrides it)", ""},
      {"run", "dimension", "integer", "", "1", "1 | 2 | 3", "the space dimension D", ""},
      {"run", "rebalance", "number", "", "0", "0 | >= 1",
       "on several ranks: at a snapshot, partition again (Zoltan RCB weighted by each "
       "particle's neighbours) when the largest rank's work over the mean passes this; 0: never",
       "mpirun with several ranks"},
  });
}

void addDiscretizationKeys(KeyReference& keys) {
  const std::string d = "discretization";
  keys.add({
      {d, "dx", "number", "m", "required (or n_left)", "> 0",
       "lattice spacing of the densest matter (equal-volume: of every matter)", ""},
      {d, "n_left", "integer", "", "none", ">= 1; not with dx",
       "dx = the x length of the leftmost matter's region / n_left", ""},
      {d, "h_over_dx", "number", "", "1.5 (3D SPH family: 1.0)", "> 0",
       "eta: smoothing length h = eta dx (the paper's h0 = 1.5 dx)", ""},
      {d, "kernel", "string", "", "\"cubic_spline\"", "pecm list: kernels", "the kernel W", ""},
      {d, "max_particles", "integer", "", "100000000", ">= 1",
       "a scene that would make more particles is bad input", ""},
      {d, "spacing", "string", "", "\"equal-volume\"", "\"equal-volume\" | \"equal-mass\"",
       "dx for every matter, or dx (rho_max / rho)^(1/D) for the lighter ones", ""},
      {d, "smoothing", "string", "", "\"fixed\" (methods solving h: \"density\")",
       "\"fixed\" | \"density\"", "h fixed, or h_i = eta (m_i / rho_i)^(1/D) at every stage", ""},
      {d, "max_h_over_dx", "number", "", "no cap", ">= h_over_dx",
       "caps the density-scaled h at this many dx", ""},
      {d, "density", "string", "", "\"continuity\" (summation methods: \"summation\")",
       "\"continuity\" | \"summation\"", "drho/dt integrated, or rho_i = sum_j m_j W_ij", ""},
      {d, "summation_start", "string", "", "\"energy\" (gsph: \"mass\")",
       "\"energy\" | \"pressure\" | \"mass\"",
       "under summation: keep e, or e from p and the summed rho, or m scaled to the scene's rho",
       ""},
      {d, "skin", "number", "", "0.25", "> 0",
       "neighbour-list skin, in units of the interaction range", ""},
      {d, "jitter", "number", "", "0", "[0, 0.5)",
       "random displacement of each lattice point, a fraction of the spacing", ""},
      {d, "jitter_seed", "integer", "", "1", "", "seed of the jitter (the same layout each run)",
       ""},
      {d, "lattice", "string", "", "\"cubic\"", "\"cubic\" | \"hexagonal\" (2D, 3D)",
       "the lattice: cubic, or triangular (2D) / fcc (3D)", ""},
      {d, "allow_gaps", "boolean", "", "false", "",
       "matter regions may leave vacuum between them (bad input otherwise)", ""},
  });
}

void addIntegratorKeys(KeyReference& keys) {
  const std::string i = "integrator";
  keys.add({
      {i, "type", "string", "", "\"arkode_erk\"",
       "\"arkode_erk\" | \"leapfrog\" | \"leapfrog-bins\"",
       "ARKODE's explicit RK, kick-drift-kick leapfrog, or leapfrog with per-particle steps", ""},
      {i, "table", "string", "", "\"ssprk3\"", "pecm list: integrator tables",
       "the Butcher table of arkode_erk", ""},
      {i, "cfl", "number", "", "0.5", "> 0, at most the table's SSP bound",
       "tau of the paper: the step's fraction of the stable step", ""},
      {i, "step", "string", "", "\"cfl\"", "\"cfl\" | \"adaptive\"",
       "fixed step cfl x stable step, or ARKODE's error control capped by it", ""},
      {i, "rtol", "number", "", "1e-4", "> 0", "relative tolerance of the adaptive step", ""},
      {i, "atol", "number", "", "1e-8", "> 0", "absolute tolerance of the adaptive step", ""},
      {i, "max_steps", "integer", "", "50000000", "> 0",
       "a run that needs more steps stops with exit 3", ""},
  });
}

void addOutputBoundaryGuardMetricKeys(KeyReference& keys) {
  keys.add({
      {"output", "every", "number", "s", "t_end / 10", "> 0", "time between snapshots", ""},
      {"output", "checkpoint_every", "number", "s", "every", "a whole multiple of every",
       "time between checkpoints: snapshots with every dataset, the restart points", ""},
      {"output", "fields", "array of strings", "", "all",
       "\"v\" \"e\" \"p\" \"c\" \"h\" \"region\"",
       "what the snapshots between checkpoints hold besides x, id, matter, m and rho", ""},
      {"boundary", "x", "string or [low, high]", "", "\"buffer\"",
       "\"buffer\" | \"wall\" | \"free\" | \"periodic\" (pecm list: boundaries)",
       "the x faces: one kind for both or [low, high]", ""},
      {"boundary", "y", "string or [low, high]", "", "\"buffer\"", "as x; 2D and 3D", "the y faces",
       ""},
      {"boundary", "z", "string or [low, high]", "", "\"buffer\"", "as x; 3D", "the z faces", ""},
      {"boundary", "buffer_safety", "number", "", "1.25", "> 0",
       "buffer width factor on the distance a signal travels by buffer_time", ""},
      {"boundary", "buffer_time", "number", "s", "t_end", "> 0",
       "the time buffers are sized for; a restart to a later t_end keeps the earlier one", ""},
      {"guards", "particle_order", "boolean", "", "true", "",
       "1D: stop when particles pass each other by more than order_tolerance h", ""},
      {"guards", "order_tolerance", "number", "h", "0.5", ">= 0",
       "how far 1D particles may pass each other", ""},
      {"guards", "dt_collapse", "number", "", "1e-6", "(0, 1)",
       "stop when the stable step falls below this fraction of the first", ""},
      {"metrics", "window", "[low, high]", "m", "the initial domain", "low < high, inside it",
       "the x range the errors are measured over", ""},
      {"metrics", "radius", "number", "m", "the problem's default", ">= 0",
       "radial problems (Noh, Sedov): the ball about the center the errors are measured over", ""},
  });
}

void addMatterKeys(KeyReference& keys) {
  const std::string m = "matter.N", r = "matter.N.region", of = "matter.N.region.of.N";
  keys.add({
      {m, "name", "string", "", "required", "unique, not empty",
       "the matter's name (output group, --set matter.NAME.KEY)", ""},
      {m, "class", "string", "", "required", "pecm list: matter classes",
       "the matter class: fluid, explosive, ray-beam, or a plugin's", ""},
      {m, "region", "table", "", "none: the matter starts empty", "a shape",
       "where the matter's particles are made", ""},
      {m, "rho", "number", "kg/m^3", "required", "> 0",
       "initial density (of a matter without region: its EOS's reference)", ""},
      {m, "p", "number", "Pa", "one of p and e", "gives e >= 0", "initial pressure", ""},
      {m, "e", "number", "J/kg", "one of p and e", ">= 0", "initial specific internal energy", ""},
      {m, "v", "number, array or table", "m/s", "0", "D components, or a radial field",
       "initial velocity: uniform, or { radial, center }", ""},
      {m, "hot_spot", "table", "", "none", "", "energy added to the particles in a ball", ""},
      {m, "factors", "table", "", "the defaults below", "",
       "the matter's modularizing factors (PECM principle 2)", ""},
      {"matter.N.v", "radial", "number", "m/s", "required", "finite",
       "speed along the outward radius (negative: inflow, Noh)", ""},
      {"matter.N.v", "center", "array of numbers", "m", "the origin", "D coordinates",
       "the center of the radial field", ""},
      {"matter.N.hot_spot", "center", "array of numbers", "m", "the origin", "D coordinates",
       "center of the hot spot", ""},
      {"matter.N.hot_spot", "radius", "number", "m", "required", "> 0", "its radius", ""},
      {"matter.N.hot_spot", "energy", "number", "J", "required", "> 0",
       "the energy added (per unit mass by particle mass)", ""},
      {"matter.N.hot_spot", "profile", "string", "", "\"uniform\"", "\"uniform\" | \"gaussian\"",
       "how the energy is spread over the ball", ""},
  });
  for (const std::string& t : {r, of}) {
    keys.add({
        {t, "shape", "string", "", "\"box\"",
         "\"box\" | \"ball\" (\"disc\" 2D, \"sphere\" 3D) | \"half-space\" | \"union\" | "
         "\"intersection\" | \"difference\"",
         "the region's shape; combinations nest through `of`", ""},
        {t, "x", "[low, high]", "m", "required for a box", "finite, low < high", "box extent in x",
         ""},
        {t, "y", "[low, high]", "m", "required for a 2D/3D box", "finite, low < high",
         "box extent in y", ""},
        {t, "z", "[low, high]", "m", "required for a 3D box", "finite, low < high",
         "box extent in z", ""},
        {t, "center", "array of numbers", "m", "required for a ball", "D coordinates",
         "ball center", ""},
        {t, "radius", "number", "m", "required for a ball", "> 0", "ball radius", ""},
        {t, "point", "array of numbers", "m", "required for a half-space", "D coordinates",
         "a point on the half-space's plane", ""},
        {t, "normal", "array of numbers", "", "required for a half-space", "not zero",
         "the outward normal: the half-space is behind the plane", ""},
        {t, "of", "array of tables", "", "required for a combination", "at least two shapes",
         "the shapes combined (union, intersection, difference of the first and the rest)", ""},
    });
  }
  const std::string f = "matter.N.factors";
  keys.add({
      {f, "alpha", "number", "", "1.0", ">= 0",
       "linear coefficient of the artificial viscosity Pi_ij (Monaghan)", ""},
      {f, "beta", "number", "", "2.0", ">= 0",
       "quadratic coefficient of the artificial viscosity Pi_ij", ""},
      {f, "eps", "number", "", "0.01", ">= 0", "singularity guard of mu_ij: r^2 + eps h^2", ""},
      {f, "g1", "number", "", "0.1", ">= 0", "heat-flux zeta_i coefficient on h c", ""},
      {f, "g2", "number", "", "0.2", ">= 0",
       "heat-flux zeta_i coefficient on h^2 (|div v| - div v)", ""},
      {f, "eta", "number", "", "0.01", ">= 0", "singularity guard of the heat flux", ""},
      {f, "delta", "number", "", "0.5", ">= 0", "velocity adjustment Phi_ij coefficient", ""},
      {f, "theta", "number", "", "0.01", ">= 0", "singularity guard of the velocity adjustment",
       ""},
  });
}

}  // namespace

void addSceneKeys(KeyReference& keys) {
  addTopLevelKeys(keys);
  addRunKeys(keys);
  addDiscretizationKeys(keys);
  addIntegratorKeys(keys);
  addOutputBoundaryGuardMetricKeys(keys);
  addMatterKeys(keys);
}

}  // namespace pecm
