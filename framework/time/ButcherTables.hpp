#pragma once
// Butcher tables by name: hand-built classic tables (ARKODE 6.4 has no SSP-RK3) and every
// built-in ARKODE ERK table by its ARKODE name.
//   forward-euler  order 1
//   ssprk2         Heun / SSP-RK2 (Shu & Osher 1988), order 2
//   ssprk3         SSP-RK3 (Shu & Osher 1988), order 3, c = (0, 1, 1/2), b = (1/6, 1/6, 2/3)
//   ARKODE_...     e.g. ARKODE_BOGACKI_SHAMPINE_4_2_3 (embedded, usable with step = "adaptive")
#include <cstdio>

#include <arkode/arkode_butcher.h>

#include <string>
#include <vector>

namespace pecm {

std::vector<std::string> butcherTableNames();
// A new table (caller frees it with ARKodeButcherTable_Free), or nullptr for an unknown name.
ARKodeButcherTable makeButcherTable(const std::string& name);
// Throws InputError "where: unknown Butcher table 'name'. Valid tables: ..." for an unknown name
// (where: the scene's file:line:column: integrator.table).
void checkButcherTable(const std::string& name, const std::string& where);

}  // namespace pecm
