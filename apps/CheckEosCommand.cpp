// pecm check-eos: the thermodynamic consistency of the EOS of every substantial matter of a
// scene (built in or a plugin's), on states around the matter's initial ones
// (framework/core/EosConsistency.hpp says which states and what each check measures).
//   pecm check-eos SCENE.toml [--plugin FILE]... [--set KEY=VALUE]...
// One table per matter; exit 0 when every check passes, 3 when one fails (each failing matter
// and check named on a last line), 2 on bad input.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/Commands.hpp"
#include "framework/core/EosConsistency.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

namespace {

void printReport(const EosConsistencyReport& report) {
  std::printf("  %-16s %7s %12s %11s  %s\n", "check", "states", "max error", "tolerance", "result");
  for (const EosCheck& c : report.checks) {
    if (c.states == 0) {
      std::printf("  %-16s %7s %12s %11.0e  %s\n", c.name.c_str(), "0", "-", c.tolerance,
                  "n/a (p does not depend on e)");
      continue;
    }
    std::printf("  %-16s %7zu %12.3e %11.0e  %s", c.name.c_str(), c.states, c.maxError, c.tolerance,
                c.passed() ? "pass" : "FAIL");
    if (!c.passed()) {
      std::printf(" (%zu beyond; worst at rho = %.6g, e = %.6g)", c.failed, c.worstRho, c.worstE);
    }
    std::printf("\n");
  }
}

template <int D>
int checkEos(const LoadedScene& l, const std::string& sceneName) {
  const Simulation<D> simulation(*l.scene, *l.catalog);
  const auto& cloud = simulation.cloud();
  const EosTolerances tolerances;
  std::printf("check-eos %s: %zu matter(s), each EOS on states around the matter's initial ones\n",
              sceneName.c_str(), simulation.matters().size());
  std::vector<std::string> failures;
  for (const SubstantialMatter* m : simulation.matters()) {
    std::vector<double> rho, e;
    if (m->begin() < m->end()) {
      rho.assign(cloud.rho() + m->begin(), cloud.rho() + m->end());
      e.assign(cloud.e() + m->begin(), cloud.e() + m->end());
    } else {  // starts empty: its EOS's reference state
      rho = {m->initialDensity()};
      e = {m->initialEnergy()};
    }
    const Eos& eos = m->eos();
    const EosSampling sampling = sampleAround(eos, rho, e);
    const EosConsistencyReport report = checkEosConsistency(eos, sampling, tolerances);
    std::printf("matter '%s' (%s): %s\n", m->name().c_str(), m->className().c_str(),
                eos.describe().c_str());
    std::string how = sampling.description;
    for (std::size_t k = how.find('\n'); k != std::string::npos; k = how.find('\n', k + 1)) {
      how.insert(k + 1, "    ");
    }
    std::printf("  %zu states: %s\n", sampling.states(), how.c_str());
    printReport(report);
    if (!report.passed()) {
      failures.push_back("matter '" + m->name() + "' (" + eos.typeName() +
                         "): " + report.failedChecks());
    }
  }
  if (failures.empty()) {
    std::printf("check-eos: every check of %zu matter(s) passes\n", simulation.matters().size());
    return 0;
  }
  for (const auto& f : failures) std::printf("check-eos: FAILED %s\n", f.c_str());
  return 3;
}

}  // namespace

int commandCheckEos(const CommandOptions& options) {
  LoadedScene l = loadScene(options);
  for (const auto& p : options.plugins) {
    l.catalog->loadPlugin(p, std::filesystem::current_path(), "--plugin");
  }
  switch (l.scene->dimension) {
    case 1:
      return checkEos<1>(l, options.scene);
    case 2:
      return checkEos<2>(l, options.scene);
    default:
      return checkEos<3>(l, options.scene);
  }
}

}  // namespace pecm
