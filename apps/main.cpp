// The pecm command line program (contract: ARCHITECTURE.md section 3).
//   pecm run SCENE.toml [--method NAME] [--set KEY=VALUE]... [--out DIR] [--quiet]
//            [--restart FILE.h5] [--explain]
//   pecm check SCENE.toml [--method NAME] [--set KEY=VALUE]...
//   pecm list [SCENE.toml] [--plugin FILE]...
//   pecm exact SCENE.toml --t T [--n N] --out FILE.csv
//   pecm compare SCENE.toml --methods sph,pecm,... [--set KEY=VALUE]... [--out DIR]
//   pecm bench SCENE.toml --methods sph,... [--integrators LIST] [--ladder KEY=V1,V2,... |
//   --variant NAME:KEY=V;...]
//              [--repeat N] [--set KEY=VALUE]... [--out DIR]
//   pecm stress --methods LIST --scenes A.toml,... --axis KEY=V1,V2,... [--jobs N] [--out DIR]
// Exit codes: 0 success, 2 bad input, 3 unstable or non-physical run, 130/143 stopped by
// SIGINT/SIGTERM (after a final snapshot), 1 anything else.
#include <unistd.h>

#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "apps/Commands.hpp"
#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"

namespace po = boost::program_options;

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onSignal(int signal) {
  gInterrupted = signal;
}

const char* kUsage =
    "usage: pecm <command> [options]\n"
    "commands:\n"
    "  run SCENE.toml [--method NAME] [--set KEY=VALUE]... [--out DIR] [--quiet] [--threads N]\n"
    "      [--restart FILE.h5] [--explain]\n"
    "  check SCENE.toml [--method NAME] [--set KEY=VALUE]...\n"
    "  list [SCENE.toml] [--plugin FILE]...\n"
    "  exact SCENE.toml --t T [--n N] --out FILE.csv\n"
    "  compare SCENE.toml --methods sph,pecm,... [--set KEY=VALUE]... [--out DIR]\n"
    "  bench SCENE.toml --methods sph,... [--integrators scene,ssprk3-cfl,leapfrog,leapfrog-bins,\n"
    "        heun-euler-adaptive,bogacki-shampine-adaptive] [--ladder KEY=V1,V2,... | --variant "
    "NAME:KEY=V;KEY=V]...\n"
    "        [--repeat N] [--append] [--tag NAME] [--set ...] [--out DIR]\n"
    "  stress --methods LIST --scenes A.toml,B.toml --axis KEY=V1,V2,... [--axis ...]\n"
    "        [--jobs N] [--timeout S] [--set ...] [--out DIR]\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  pecm::CommandOptions options;
  std::string methods, integrators;
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("method", po::value<std::string>(&options.method),
                                                 "method (overrides run.method)")(
      "set", po::value<std::vector<std::string>>(&options.overrides)->composing(),
      "override a scene key: --set discretization.dx=2.5e-4")(
      "out", po::value<std::string>(&options.outDir)->default_value("results"), "output directory")(
      "quiet,q", po::bool_switch(&options.quiet), "no progress line")(
      "explain", po::bool_switch(&options.explain),
      "print the module graph (fields read and written, ARKODE part) before running (pecm run)")(
      "restart", po::value<std::string>(&options.restart),
      "continue the run of this output file from its last snapshot (pecm run)")(
      "t", po::value<double>(&options.time), "time of the exact solution (pecm exact)")(
      "n", po::value<long>(&options.samples)->default_value(1000), "sample points (pecm exact)")(
      "methods", po::value<std::string>(&methods), "comma-separated methods (compare, bench)")(
      "integrators", po::value<std::string>(&integrators),
      "comma-separated integrator presets (pecm bench)")(
      "ladder", po::value<std::string>(&options.ladder), "KEY=V1,V2,... (pecm bench)")(
      "variant", po::value<std::vector<std::string>>(&options.variants)->composing(),
      "NAME:KEY=V[;KEY=V]..., a named set of overrides as one rung (pecm bench)")(
      "repeat", po::value<long>(&options.repeat)->default_value(3), "runs per rung (pecm bench)")(
      "append", po::bool_switch(&options.append), "add rows to the existing table (pecm bench)")(
      "tag", po::value<std::string>(&options.tag), "method column METHOD/TAG (pecm bench)")(
      "scenes", po::value<std::string>(&options.scenesList),
      "comma-separated scenes (pecm stress)")(
      "axis", po::value<std::vector<std::string>>(&options.axes)->composing(),
      "KEY=V1,V2,..., one axis of the stress matrix (pecm stress)")(
      "jobs", po::value<long>(&options.jobs)->default_value(2), "runs at a time (pecm stress)")(
      "timeout", po::value<double>(&options.timeout)->default_value(1800.0),
      "seconds a run may take before it counts as a hang (pecm stress)")(
      "threads", po::value<long>(&options.threads)->default_value(0),
      "threads of the particle loops (0: OMP_NUM_THREADS, else all cores; pecm bench and "
      "stress give each run 1 unless set)")(
      "plugin", po::value<std::vector<std::string>>(&options.plugins)->composing(),
      "load a plugin (pecm list)")("scene", po::value<std::string>(&options.scene), "scene file");
  po::positional_options_description positional;
  positional.add("scene", 1);
  try {
    po::variables_map vm;
    po::store(
        po::command_line_parser(argc - 1, argv + 1).options(desc).positional(positional).run(), vm);
    po::notify(vm);
    options.outGiven = !vm["out"].defaulted();
    options.methods = pecm::splitList(methods);
    options.integrators = pecm::splitList(integrators);
    if (vm.count("help")) {
      std::cout << kUsage << desc;
      return 0;
    }
  } catch (const po::error& e) {
    std::cerr << "pecm " << command << ": " << e.what() << "\n" << kUsage;
    return 2;
  }
  options.progress = !options.quiet && isatty(STDERR_FILENO);
  if (options.threads < 0) {
    std::cerr << "pecm " << command << ": --threads must be >= 0 (0: the default), got "
              << options.threads << "\n";
    return 2;
  }
  pecm::setThreadCount(static_cast<int>(options.threads));
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  options.interrupt = &gInterrupted;

  try {
    if (command == "run") return pecm::commandRun(options);
    if (command == "check") return pecm::commandCheck(options);
    if (command == "list") return pecm::commandList(options);
    if (command == "exact") return pecm::commandExact(options);
    if (command == "compare") return pecm::commandCompare(options);
    if (command == "bench") return pecm::commandBench(options);
    if (command == "stress") return pecm::commandStress(options);
    std::cerr << "pecm: unknown command '" << command
              << "'. Valid commands: bench, check, compare, exact, list, run, stress\n"
              << kUsage;
    return 2;
  } catch (const pecm::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const pecm::UnstableError& e) {
    std::cerr << "unstable: " << e.what() << "\n";
    return 3;
  } catch (const pecm::InterruptedError& e) {
    std::cerr << "interrupted: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
