#include "framework/time/ButcherTables.hpp"

#include "framework/base/Errors.hpp"

#include <arkode/arkode_butcher_erk.h>

#include <sstream>

namespace pecm {

namespace {

const char* kArkodeTables[] = {
    "ARKODE_HEUN_EULER_2_1_2",     "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3",
    "ARKODE_ZONNEVELD_5_3_4",      "ARKODE_ARK436L2SA_ERK_6_3_4",   "ARKODE_SAYFY_ABURUB_6_3_4",
    "ARKODE_CASH_KARP_6_4_5",      "ARKODE_FEHLBERG_6_4_5",         "ARKODE_DORMAND_PRINCE_7_4_5",
    "ARKODE_ARK548L2SA_ERK_8_4_5", "ARKODE_VERNER_8_5_6",           "ARKODE_FEHLBERG_13_7_8",
    "ARKODE_KNOTH_WOLKE_3_3",      "ARKODE_ARK437L2SA_ERK_7_3_4",   "ARKODE_ARK548L2SAb_ERK_8_4_5"};

// A table without embedding; A is row-major s x s.
ARKodeButcherTable explicitTable(int s, int q, std::vector<double> c, std::vector<double> A,
                                 std::vector<double> b) {
  return ARKodeButcherTable_Create(s, q, 0, c.data(), A.data(), b.data(), nullptr);
}

// Ketcheson's SSPRK(10,4) from its low-storage Shu-Osher form (Ketcheson 2008, SIAM J. Sci.
// Comput. 30, eq. 6.1): stages 2-5 add dt/6 per earlier stage; stages 6-10 take dt/15 of each
// of the first five and dt/6 of each later one; b = 1/10 each.
ARKodeButcherTable ssprk104() {
  constexpr int s = 10;
  std::vector<double> c(s), A(s * s, 0.0), b(s, 0.1);
  for (int i = 1; i < s; ++i) {
    for (int j = 0; j < i; ++j) A[i * s + j] = (i >= 5 && j < 5) ? 1.0 / 15.0 : 1.0 / 6.0;
    for (int j = 0; j < i; ++j) c[i] += A[i * s + j];
  }
  return explicitTable(s, 4, c, A, b);
}

}  // namespace

std::vector<std::string> butcherTableNames() {
  std::vector<std::string> names{"forward-euler", "ssprk2", "ssprk3", "ssprk43", "ssprk104", "rk4"};
  for (const char* n : kArkodeTables) names.emplace_back(n);
  return names;
}

ARKodeButcherTable makeButcherTable(const std::string& name) {
  if (name == "forward-euler") return explicitTable(1, 1, {0.0}, {0.0}, {1.0});
  if (name == "ssprk2") return explicitTable(2, 2, {0.0, 1.0}, {0.0, 0.0, 1.0, 0.0}, {0.5, 0.5});
  if (name == "ssprk3") {
    return explicitTable(3, 3, {0.0, 1.0, 0.5}, {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.25, 0.25, 0.0},
                         {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0});
  }
  if (name == "ssprk43") {
    const double s6 = 1.0 / 6.0;
    return explicitTable(
        4, 3, {0.0, 0.5, 1.0, 0.5},
        {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0, s6, s6, s6, 0.0},
        {s6, s6, s6, 0.5});
  }
  if (name == "ssprk104") return ssprk104();
  if (name == "rk4") {
    return explicitTable(
        4, 4, {0.0, 0.5, 0.5, 1.0},
        {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0},
        {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0});
  }
  for (const char* n : kArkodeTables) {
    if (name == n) return ARKodeButcherTable_LoadERKByName(n);
  }
  return nullptr;
}

void checkButcherTable(const std::string& name, const std::string& where) {
  if (ARKodeButcherTable t = makeButcherTable(name)) {
    ARKodeButcherTable_Free(t);
    return;
  }
  std::string list;
  for (const auto& n : butcherTableNames()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(where + ": unknown Butcher table '" + name + "'. Valid tables: " + list);
}

double sspCoefficient(const std::string& name) {
  if (name == "ssprk43") return 2.0;
  if (name == "ssprk104") return 6.0;
  return 1.0;
}

void checkCfl(const IntegratorSettings& settings) {
  const bool leapfrog = settings.type == "leapfrog" || settings.type == "leapfrog-bins";
  const double bound = leapfrog ? 1.0 : sspCoefficient(settings.table);
  const double cfl = settings.cfl;
  if (cfl > 0.0 && cfl <= bound) return;
  std::ostringstream s;
  if (leapfrog) {
    s << settings.cflWhere << ": must be in (0, 1] for the leapfrog (got " << cfl << ")";
  } else {
    s << settings.cflWhere << ": must be in (0, " << bound << "] for table '" << settings.table
      << "' (got " << cfl << "); the SSP tables allow more: ssprk43 up to 2, ssprk104 up to 6";
  }
  throw InputError(s.str());
}

}  // namespace pecm
