// The scene keys of the built-in matter classes (fluid, explosive, solid, ray beam), strength
// models and EOS
// (ideal-gas, jwl, linear-mie-gruneisen, mie-gruneisen, tillotson): docs/scene-reference.md. The
// defaults and allowed values are those of the readers in materials/*.cpp (and of the example
// plugins' EOS, whose keys a scene may hold once the plugin is loaded). A table keyed by matter
// name (a beam's absorption) is written with MATTER for the name.
#include "materials/MaterialsBuiltins.hpp"

namespace pecm {

namespace {

void addMatterClassKeys(KeyReference& keys) {
  const std::string m = "matter.N";
  const std::string substantial = "class \"fluid\" | \"explosive\" | \"solid\"";
  keys.add({
      {m, "eos", "table", "", "required", "a table with `type`",
       "the equation of state p(rho, e) and sound speed c(rho, e): matter.N.eos", substantial},
      {m, "negative_pressure", "string", "", "\"allow\"", "\"allow\" | \"cavitate\"",
       "tension as the EOS gives it, or the pressure floored at p_cavitation", "class \"fluid\""},
      {m, "p_cavitation", "number", "Pa", "0", "only with negative_pressure = \"cavitate\"",
       "the cavitation floor: p = max(p_EOS, p_cavitation); c is the EOS's (0 where it has none)",
       "class \"fluid\""},
      {m, "detonation", "table", "", "required", "", "the program burn into the products matter",
       "class \"explosive\""},
      {m, "strength", "table", "", "required", "a table with `model`",
       "the strength model: shear modulus and yield stress of the deviator (matter.N.strength)",
       "class \"solid\""},
      {m, "direction", "array of numbers", "", "+x", "D components, finite, not zero",
       "the beam's direction of propagation (normalised)", "class \"ray-beam\""},
      {m, "intensity", "number or table", "W/m^2", "0", ">= 0; a table { t, value }",
       "the intensity entering the matter: constant, or a piecewise-linear time profile",
       "class \"ray-beam\""},
      {m, "absorption", "table", "", "{} (kappa = 0 everywhere)", "substantial matters by name",
       "mass absorption coefficient per matter in dI/ds = -kappa_m rho I (Beer-Lambert)",
       "class \"ray-beam\""},
  });
  const std::string d = "matter.N.detonation", explosive = "class \"explosive\"";
  keys.add({
      {d, "point", "array of numbers", "m", "required", "D coordinates (1D: a number too)",
       "the detonation point; a particle is lit at t_l = time + |X - point| / speed", explosive},
      {d, "speed", "number or string", "m/s", "required", "> 0 | \"chapman-jouguet\"",
       "detonation speed D; \"chapman-jouguet\": D_CJ of the products from the explosive's state",
       explosive},
      {d, "energy", "number", "J/kg", "0", ">= 0",
       "chemical energy q released into the products over the burn width", explosive},
      {d, "width", "number", "", "2", "> 0",
       "burn width, in smoothing lengths h0 = h_over_dx dx (burn time width / D)", explosive},
      {d, "time", "number", "s", "0", ">= 0", "the time the front leaves the point", explosive},
      {d, "products", "string", "", "required", "a substantial matter of the scene, not itself",
       "the matter the burnt particles move to (usually one without region)", explosive},
  });
  const std::string i = "matter.N.intensity", beam = "class \"ray-beam\"";
  keys.add({
      {i, "t", "array of numbers", "s", "required", "strictly increasing, not empty",
       "the profile's times; the intensity is held beyond its ends", beam},
      {i, "value", "array of numbers", "W/m^2", "required", "finite, >= 0, one per time",
       "the intensity at each time, linear in between", beam},
      {"matter.N.absorption", "MATTER", "number", "m^2/kg", "0",
       ">= 0; MATTER a substantial matter",
       "kappa_m of the matter named MATTER (absorption = { metal = 0.02 }); omitted: transparent",
       beam},
  });
}

void addStrengthKeys(KeyReference& keys) {
  const std::string t = "matter.N.strength";
  const std::string epp = "strength model \"elastic-plastic\"",
                    jc = "strength model \"johnson-cook\"";
  const std::string sg = "strength model \"steinberg-guinan\"";
  keys.add({
      {t, "model", "string", "", "required",
       "\"elastic-plastic\" | \"johnson-cook\" | \"steinberg-guinan\" (pecm list: strength "
       "models; plugins add more)",
       "the strength model; its parameters follow (docs/solids.md)", "class \"solid\""},
      {t, "G", "number", "Pa", "required", "> 0", "shear modulus", epp + " | " + jc},
      {t, "Y0", "number", "Pa", "required", ">= 0",
       "yield stress (von Mises, uniaxial; 0: no deviatoric stress)", epp + " | " + sg},
      {t, "A", "number", "Pa", "required", ">= 0", "initial yield stress of Y = (A + B eps_p^n)...",
       jc},
      {t, "B", "number", "Pa", "required", ">= 0", "hardening modulus of B eps_p^n", jc},
      {t, "n", "number", "", "required", "> 0 (steinberg-guinan: >= 0)", "hardening exponent",
       jc + " | " + sg},
      {t, "C", "number", "", "required", ">= 0", "strain-rate coefficient of 1 + C ln(eps_dot*)",
       jc},
      {t, "m", "number", "", "required", "> 0", "thermal softening exponent of 1 - T*^m", jc},
      {t, "t_melt", "number", "K", "required", "> t_room", "melt temperature (Y = 0 from it on)",
       jc},
      {t, "t_room", "number", "K", "298", "> 0", "room temperature: T* = 0 and e = 0 there", jc},
      {t, "eps_dot0", "number", "1/s", "1", "> 0", "reference strain rate of eps_dot*", jc},
      {t, "cv", "number", "J/(kg K)", "required", "> 0", "specific heat: T = T0 + e / cv",
       jc + " | " + sg},
      {t, "G0", "number", "Pa", "required", "> 0", "shear modulus at p = 0, T = t0", sg},
      {t, "Y_max", "number", "Pa", "required", ">= Y0", "the work-hardening cap", sg},
      {t, "beta", "number", "", "required", ">= 0", "hardening of [1 + beta (eps_p + eps_i)]^n",
       sg},
      {t, "eps_i", "number", "", "0", ">= 0", "initial plastic strain", sg},
      {t, "dG_dp", "number", "", "required", ">= 0", "dG/dp at the reference (A = dG_dp / G0)", sg},
      {t, "dG_dT", "number", "Pa/K", "required", "<= 0", "dG/dT at the reference (h = -dG_dT / G0)",
       sg},
      {t, "t_melt0", "number", "K", "required", "> 0", "melt temperature at rho0", sg},
      {t, "a", "number", "", "required", ">= 0",
       "the melt law's exponent: T_m = t_melt0 exp(2a (1 - 1/eta)) eta^(2(gamma0 - a - 1/3))", sg},
      {t, "gamma0", "number", "", "required", ">= 0", "Grueneisen Gamma of the melt law", sg},
      {t, "rho0", "number", "kg/m^3", "the matter's rho", "> 0",
       "reference density of eta = rho/rho0", sg},
      {t, "t0", "number", "K", "300", "> 0", "reference temperature (e = 0 there)", sg},
  });
}

void addEosKeys(KeyReference& keys) {
  const std::string e = "matter.N.eos";
  const std::string ideal = "eos type \"ideal-gas\"", jwl = "eos type \"jwl\"";
  const std::string mg = "eos type \"linear-mie-gruneisen\"";
  const std::string shock = "eos type \"mie-gruneisen\"";
  const std::string till = "eos type \"tillotson\"";
  const std::string stiffened = "eos type \"stiffened-gas\" (plugin pecm_stiffened_gas)";
  keys.add({
      {e, "type", "string", "", "required",
       "\"ideal-gas\" | \"jwl\" | \"linear-mie-gruneisen\" | \"mie-gruneisen\" | \"tillotson\" "
       "(pecm list: eos; plugins add more)",
       "the EOS; its parameters follow", ""},
      {e, "gamma", "number", "", "required", "> 1", "adiabatic index: p = (gamma - 1) rho e",
       ideal},
      {e, "A", "number", "Pa", "required", "> 0",
       "first JWL coefficient: p = A (1 - omega/(R1 V)) e^(-R1 V) + B (...) + omega rho e", jwl},
      {e, "B", "number", "Pa", "0", ">= 0",
       "second JWL coefficient, of the (1 - omega/(R2 V)) e^(-R2 V) term", jwl},
      {e, "R1", "number", "", "required", "> 0, > R2", "first JWL exponent (V = rho0 / rho)", jwl},
      {e, "R2", "number", "", "required", "> 0", "second JWL exponent", jwl},
      {e, "omega", "number", "", "required", "> 0", "Grueneisen coefficient omega (omega rho e)",
       jwl},
      {e, "rho0", "number", "kg/m^3", "the matter's rho", "> 0",
       "reference density of V = rho0 / rho (the unreacted explosive's)", jwl},
      {e, "c0", "number", "m/s", "0", ">= 0", "bulk sound speed: p = c0^2 (rho - rho0) + ...", mg},
      {e, "gamma", "number", "", "required", ">= 1 (> 1 with sound_speed \"gamma-law\")",
       "thermal term: p = ... + (gamma - 1) rho e (Table 2; 1: no thermal pressure)", mg},
      {e, "rho0", "number", "kg/m^3", "the matter's rho", "> 0",
       "reference density of the compression term c0^2 (rho - rho0)", mg},
      {e, "sound_speed", "string", "", "\"consistent\"", "\"consistent\" | \"gamma-law\"",
       "c^2 = c0^2 + (gamma - 1)(e + p/rho), or gamma (gamma - 1) e (Table 2's two formulas)", mg},
      {e, "c0", "number", "m/s", "required", "> 0",
       "bulk sound speed, the intercept of the Hugoniot Us = c0 + s up", shock},
      {e, "s", "number", "", "required", ">= 0",
       "slope of the Hugoniot Us = c0 + s up (its pole: rho = rho0 s / (s - 1))", shock},
      {e, "gamma0", "number", "", "required", ">= 0",
       "Grueneisen Gamma at rho0; Gamma rho = Gamma0 rho0: p = p_H + Gamma0 rho0 (e - e_H)", shock},
      {e, "rho0", "number", "kg/m^3", "the matter's rho", "> 0",
       "reference density of the Hugoniot (eta = 1 - rho0 / rho); below it p = c0^2 (rho - rho0) "
       "+ Gamma0 rho0 e",
       shock},
      {e, "a", "number", "", "required", ">= 0", "Tillotson a: p_c = (a + b / w) rho e + ...",
       till},
      {e, "b", "number", "", "required", ">= 0", "Tillotson b, with w = e / (E0 eta^2) + 1", till},
      {e, "A", "number", "Pa", "required", "> 0", "bulk modulus term A mu of p_c (and of p_e)",
       till},
      {e, "B", "number", "Pa", "required", ">= 0", "the B mu^2 term of p_c", till},
      {e, "E0", "number", "J/kg", "required", "> 0", "energy scale of w = e / (E0 eta^2) + 1",
       till},
      {e, "E_iv", "number", "J/kg", "required", "> 0",
       "incipient vaporization: below it an expanded state takes p_c", till},
      {e, "E_cv", "number", "J/kg", "required", "> E_iv",
       "complete vaporization: above it an expanded state takes p_e (linear in between)", till},
      {e, "alpha", "number", "", "required", ">= 0",
       "decay exp(-alpha z^2) of p_e, z = rho0/rho - 1", till},
      {e, "beta", "number", "", "required", ">= 0", "decay exp(-beta z) of A mu in p_e", till},
      {e, "rho0", "number", "kg/m^3", "the matter's rho", "> 0",
       "reference density of eta = rho / rho0", till},
      {e, "gamma", "number", "", "required", "> 1",
       "adiabatic index: p = (gamma - 1) rho e - gamma p_inf", stiffened},
      {e, "p_inf", "number", "Pa", "0", ">= 0", "stiffening pressure (water: 6.0e8)", stiffened},
  });
}

}  // namespace

void addMaterialKeys(KeyReference& keys) {
  addMatterClassKeys(keys);
  addEosKeys(keys);
  addStrengthKeys(keys);
}

}  // namespace pecm
