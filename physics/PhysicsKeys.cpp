// The scene keys of the built-in methods' option tables ([sph], [pecm], [crksph], ...), the
// physics modules ([[module]] by type) and the boundaries: docs/scene-reference.md. The
// defaults and allowed values are those of the readers: physics/sph/SphHydro.ipp (the SPH
// family), physics/pecm/PecmReading.cpp, the other hydro modules' constructors and
// physics/conduction/HeatConduction.cpp. The boundaries read no keys of their own (their
// [boundary] keys are the framework's). A table keyed by matter name (a module's conductivity)
// is written with MATTER for the name.
#include "physics/PhysicsBuiltins.hpp"

namespace pecm {

namespace {

const char* kPairStates = "\"mean\" | \"riemann\" | \"riemann-interface\"";

// The top-level tables: one per method, each read by that method's modules (and checked by
// building them when another method runs: pecm compare, --method).
void addMethodTables(KeyReference& keys) {
  keys.add({
      {"", "sph", "table", "", "none", "", "options of method sph (standard SPH, eqs. 1-3)", ""},
      {"", "sph-gradh", "table", "", "none", "", "options of method sph-gradh (grad-h SPH)", ""},
      {"", "gsph", "table", "", "none", "", "options of method gsph (Godunov SPH)", ""},
      {"", "pecm", "table", "", "none", "", "options of method pecm: its reading of the equations",
       ""},
      {"", "pecm-literal", "table", "", "none", "",
       "options of method pecm-literal (pecm's options, the literal preset)", ""},
      {"", "pecm-consistent", "table", "", "none", "",
       "options of method pecm-consistent (pecm's options, p_j - p_i in momentum)", ""},
      {"", "crksph", "table", "", "none", "", "options of method crksph (conservative RK SPH)", ""},
      {"", "rkpm", "table", "", "none", "", "options of method rkpm (reproducing-kernel gradient)",
       ""},
      {"", "cspm", "table", "", "none", "", "options of method cspm (CSPM's corrected gradient)",
       ""},
      {"", "msph", "table", "", "none", "", "options of method msph (MSPH's gradient)", ""},
  });
}

// The discrete forms of the SPH family ([sph], [rkpm], [cspm], [msph]): SphHydro.ipp, with the
// defaults of each method's correction (kDefaultForms).
void addSphFormKeys(KeyReference& keys, const std::string& t, bool plain) {
  keys.add({
      {t, "continuity", "string", "", plain ? "\"mass\"" : "\"volume\"", "\"mass\" | \"volume\"",
       "mass: eq. 1, sum_j m_j v_ij . grad W; volume: rho_i sum_j V_j v_ij . grad W",
       "discretization.density \"continuity\""},
      {t, "momentum_form", "string", "", plain ? "\"symmetric\"" : "\"difference\"",
       "\"symmetric\" | \"difference\"",
       "eq. 2, or -(1/rho_i) sum_j V_j (p_j - p_i) grad W - sum_j m_j Pi_ij grad W", ""},
      {t, "energy_form", "string", "", plain ? "\"symmetric\"" : "\"difference\"",
       "\"symmetric\" | \"own-pressure\" | \"difference\"",
       "eq. 3; sum_j m_j (p_i/rho_i^2 + Pi/2) v_ij . grad W; or (p_i/rho_i) sum_j V_j v_ij . grad "
       "W",
       ""},
      {t, "pair_state", "string", "", "\"mean\"", kPairStates,
       "pair means, or the acoustic Riemann state on every pair / pairs of two matters (no Pi)",
       ""},
  });
}

// PECM's reading (PecmReading.cpp) for one of its three methods: each option defaults to the
// preset `reading` names (pecm: "compatible"; pecm-literal, pecm-consistent: "literal").
void addPecmKeys(KeyReference& keys, const std::string& t) {
  const bool compatible = t == "pecm", consistent = t == "pecm-consistent";
  // An option whose default is the preset's, with the other preset's value where the method
  // takes both.
  auto preset = [&](const std::string& ifCompatible, const std::string& ifLiteral) {
    if (consistent) return ifLiteral;
    return compatible ? ifCompatible + " (reading \"literal\": " + ifLiteral + ")"
                      : ifLiteral + " (reading \"compatible\": " + ifCompatible + ")";
  };
  keys.add({
      {t, "reading", "string", "", compatible ? "\"compatible\"" : "\"literal\"",
       consistent ? "\"literal\"" : "\"compatible\" | \"literal\"",
       consistent ? "the preset of the options below: the equations as printed, p_j - p_i aside"
                  : "the preset of the options below: the compatible reading, or the equations as "
                    "printed",
       ""},
      {t, "order", "integer", "", "2", "1 | 2",
       "n_c, the order of both reproducing kernels W^RKPM and W^PECM (Table 3)", ""},
      {t, "pressure", "string", "", consistent ? "\"difference\"" : "\"literal\"",
       "\"literal\" | \"difference\"", "p_j in the momentum equation, or p_j - p_i", ""},
      {t, "gradient", "string", "", preset("\"full-within\"", "\"kernel\""),
       "\"kernel\" | \"full\" | \"full-within\"",
       "grad W^PECM: C_i held fixed, differentiated too, or full within a matter only", ""},
      {t, "heat_gradient", "string", "", "\"kernel\"",
       "\"kernel\" | \"rkpm\" (not with energy \"compatible\")",
       "the heat flux's H_ij . grad W_ij (heat flows hot to cold), or . grad W^RKPM as printed",
       ""},
      {t, "viscous_work", "string", "", "\"rkpm\"", "\"rkpm\" | \"kernel\"",
       "the viscous work (Pi_ij / 2) u_ij . grad W^RKPM as printed, or . grad W_ij (only heats)",
       "energy \"printed\""},
      {t, "momentum", "string", "", preset("\"antisymmetric\"", "\"printed\""),
       "\"printed\" | \"antisymmetric\" (with pressure \"literal\")",
       "the printed momentum sum, or less the reverse pair's reaction (m_i a_ij = -m_j a_ji)", ""},
      {t, "energy", "string", "", preset("\"compatible\"", "\"printed\""),
       "\"printed\" | \"compatible\" (with momentum \"antisymmetric\")",
       "the printed energy equation, or each pair's work -m_i a_ij . v_ij split (exact energy)",
       ""},
      {t, "work_split", "string", "", preset("\"energy-weighted\"", "\"equal\""),
       "\"equal\" | \"energy-weighted\"",
       "the pair's work half to each side, or CRKSPH's shares (heat the colder, cool the hotter)",
       "energy \"compatible\""},
      {t, "split_scale", "string", "", "\"smaller\"", "\"sum\" | \"smaller\"",
       "the energy-weighted split's scale: w (|e_i| + |e_j|), or w min(|e_i|, |e_j|)",
       "work_split \"energy-weighted\""},
      {t, "split_width", "number", "", "0.1", ">= 0",
       "w, the energy-weighted split's width relative to the energies",
       "work_split \"energy-weighted\""},
      {t, "corrections", "string", "", "\"per-stage\"", "\"per-stage\" | \"per-step\"",
       "the kernels' coefficients at every stage, or at a step's first and kept through it", ""},
      {t, "viscosity", "string", "", "\"mean\"", "\"mean\" | \"limited\"",
       "Pi_ij from v_ij . x_ij, or from CRKSPH's limited reconstruction to the pair's midpoint",
       ""},
      {t, "adjust_switch", "string", "", preset("\"approach\"", "\"always\""),
       "\"always\" | \"approach\" | \"approach-within\" | \"interface\"",
       "Phi_ij on every pair, approaching ones, across matters and approaching, across only", ""},
      {t, "heat_switch", "string", "", preset("\"convergence\"", "\"always\""),
       "\"always\" | \"convergence\" | \"approach\"",
       "zeta as printed, without its g1 h c part (H only where div v < 0), or on approach only",
       ""},
      {t, "adjust_work", "string", "", "\"exchange\"", "\"exchange\" | \"none\" | \"isentropic\"",
       "Phi's energy: -(1/2) a_ij . Phi_ij to each side, none, or each side's p dV and a mass "
       "share",
       "energy \"compatible\""},
      {t, "pair_state", "string", "", "\"mean\"", kPairStates,
       "Pi and Phi, or the acoustic Riemann state in their place on every pair / across matters",
       ""},
  });
}

void addMethodKeys(KeyReference& keys) {
  for (const char* t : {"sph", "rkpm", "cspm", "msph"}) {
    addSphFormKeys(keys, t, std::string(t) == "sph");
  }
  keys.add({
      {"rkpm", "order", "integer", "", "1", "0 | 1 | 2",
       "n_c of the reproducing-kernel gradient: Shepard, linear or quadratic", ""},
  });
  for (const char* t : {"pecm", "pecm-literal", "pecm-consistent"}) addPecmKeys(keys, t);
  const std::string g = "sph-gradh";
  keys.add({
      {g, "alpha", "number", "", "0.8", ">= 0",
       "viscosity coefficient of Pi_ij = -alpha_ij v_sig w / (rho_i + rho_j) (Monaghan 1997)", ""},
      {g, "beta", "number", "", "3.0", ">= 0",
       "signal-velocity coefficient: v_sig = c_i + c_j - beta w", ""},
      {g, "balsara", "boolean", "", "true", "",
       "Balsara (1995) switch: alpha_i = alpha |div v| / (|div v| + |curl v| + 1e-4 c/h)", ""},
      {g, "alpha_u", "number", "", "0.0", ">= 0",
       "artificial conductivity coefficient (Price 2008, eq. 28); 0: off", ""},
  });
  keys.add({
      {"gsph", "riemann", "string", "", "\"hllc\"", "\"hllc\" | \"acoustic\"",
       "the pair's Riemann solver: HLLC with Davis's wave speeds, or the acoustic one", ""},
      {"gsph", "limiter", "string", "", "\"minmod\"", "\"minmod\" | \"van-leer\" | \"none\"",
       "limiter of p and u reconstructed to the pair's midpoint; \"none\": first order", ""},
      {"gsph", "work_split", "string", "", "\"energy-weighted\"",
       "\"energy-weighted\" | \"contact\"",
       "pair work: CRKSPH's shares, or the work at the contact's U* (Cha & Whitworth 2003, eq. 40)",
       ""},
  });
  const std::string c = "crksph";
  keys.add({
      {c, "cl", "number", "", "2.0", ">= 0",
       "linear viscosity coefficient C_l of Q_i = rho_i (-C_l c_i mu_i + C_q mu_i^2)", ""},
      {c, "cq", "number", "", "1.0", ">= 0", "quadratic viscosity coefficient C_q of Q_i", ""},
      {c, "work_split", "string", "", "\"energy-weighted\"", "\"equal\" | \"energy-weighted\"",
       "the pair's work half to each side, or to the colder (heating) and hotter (cooling)", ""},
      {c, "split_scale", "string", "", "\"sum\"", "\"sum\" | \"smaller\"",
       "the energy-weighted split's scale: w (|e_i| + |e_j|), or w min(|e_i|, |e_j|) (Sedov)",
       "work_split \"energy-weighted\""},
      {c, "split_width", "number", "", "0.1", ">= 0",
       "w in chi = sgn(W) (e_j - e_i) / (|e_j - e_i| + w (|e_i| + |e_j|))",
       "work_split \"energy-weighted\""},
      {c, "pair_state", "string", "", "\"mean\"", kPairStates,
       "pair means with Q, or the acoustic Riemann state's P* on every pair / across matters", ""},
      {c, "reconstruction", "string", "", "\"none\"", "\"none\" | \"limited\"",
       "Q from v_ij, or from velocities reconstructed to the midpoint, van Leer limited", ""},
  });
}

// [[module]] tables: the type, and the keys of the modules that read their table.
void addModuleKeys(KeyReference& keys) {
  const std::string m = "module.N", heat = "module type \"heat-conduction\"";
  keys.add({
      {m, "type", "string", "", "required",
       "pecm list: modules (\"heat-conduction\"; plugins add more), not already in the run",
       "the module to add after the method's and the matters'", ""},
      {m, "integration", "string", "", "\"implicit\"", "\"implicit\" | \"explicit\"",
       "ARKODE's implicit (IMEX) part, or explicit with dt <= 0.3 rho c_v h^2 / k", heat},
      {m, "eta", "number", "", "0.01", "> 0",
       "eta_h of the guard r_ij^2 + (eta_h h_ij)^2 (Cleary & Monaghan 1999, eq. 9, print 0.1)",
       heat},
      {m, "correction", "string", "", "\"normalized\"", "\"normalized\" | \"none\"",
       "each pair times 2 / (S_i + S_j), exact for quadratic T on a lattice, or as printed", heat},
      {m, "conductivity", "table", "", "{} (no conduction)", "substantial matters by name",
       "thermal conductivity k per matter; harmonic mean across a contact", heat},
      {m, "heat_capacity", "table", "", "{} (required where k > 0)",
       "substantial matters by name; > 0 where k > 0", "c_v per matter: T = e / c_v", heat},
      {"module.N.conductivity", "MATTER", "number", "W/(m K)", "0",
       ">= 0; MATTER a substantial matter",
       "k of the matter named MATTER (conductivity = { metal = 50.0 })", heat},
      {"module.N.heat_capacity", "MATTER", "number", "J/(kg K)", "0",
       ">= 0, > 0 where the matter conducts; MATTER a substantial matter",
       "c_v of the matter named MATTER (heat_capacity = { metal = 450.0 })", heat},
      {m, "acceleration", "array of numbers", "m/s^2", "required", "D components",
       "the uniform body force g: dv/dt += g, its work into the external-energy account",
       "module type \"body-force\" (plugin pecm_body_force)"},
  });
}

}  // namespace

void addPhysicsKeys(KeyReference& keys) {
  addMethodTables(keys);
  addMethodKeys(keys);
  addModuleKeys(keys);
}

}  // namespace pecm
