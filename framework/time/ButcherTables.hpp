#pragma once
// Butcher tables by name: hand-built classic tables (ARKODE 6.4 has no SSP-RK3) and every
// built-in ARKODE ERK table by its ARKODE name.
//   forward-euler  order 1
//   ssprk2         Heun / SSP-RK2 (Shu & Osher 1988), order 2
//   ssprk3         SSP-RK3 (Shu & Osher 1988), order 3, c = (0, 1, 1/2), b = (1/6, 1/6, 2/3);
//                  SSP coefficient 1 (stable and monotone where forward Euler is, at cfl <= 1)
//   ssprk43        SSPRK(4,3) (Kraaijevanger 1991; Spiteri & Ruuth 2002), order 3, four stages,
//                  SSP coefficient 2: cfl <= 2, or 0.5 per stage against ssprk3's 1/3
//   ssprk104       SSPRK(10,4) (Ketcheson 2008), order 4, ten stages, SSP coefficient 6:
//                  cfl <= 6, or 0.6 per stage
//   rk4            the classical fourth-order Runge-Kutta method (not SSP)
//   ARKODE_...     e.g. ARKODE_BOGACKI_SHAMPINE_4_2_3 (embedded, usable with step = "adaptive")
#include <cstdio>

#include <arkode/arkode_butcher.h>

#include "framework/scene/Scene.hpp"

#include <string>
#include <vector>

namespace pecm {

std::vector<std::string> butcherTableNames();
// A new table (caller frees it with ARKodeButcherTable_Free), or nullptr for an unknown name.
ARKodeButcherTable makeButcherTable(const std::string& name);
// Throws InputError "where: unknown Butcher table 'name'. Valid tables: ..." for an unknown name
// (where: the scene's file:line:column: integrator.table).
void checkButcherTable(const std::string& name, const std::string& where);
// The table's SSP coefficient C: the step is monotone and stable wherever forward Euler's is,
// up to C times forward Euler's step. 1 for the tables that are not SSP (their cfl bound is the
// same as forward Euler's: the stable step itself).
double sspCoefficient(const std::string& name);
// Throws InputError "integrator.cfl: must be in (0, C] ..." (at the scene's file:line:column)
// when cfl exceeds its bound: the table's SSP coefficient, or 1 for the leapfrog.
void checkCfl(const IntegratorSettings& settings);

}  // namespace pecm
