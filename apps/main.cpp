// The pecm command line program (contract: ARCHITECTURE.md section 3).
//   pecm run SCENE.toml [--method NAME] [--set KEY=VALUE]... [--out DIR] [--quiet]
//            [--restart FILE.h5] [--explain]
//   pecm run --restart FILE.h5 [--set KEY=VALUE]...   (the scene recorded in the file)
//   pecm check SCENE.toml [--method NAME] [--set KEY=VALUE]...
//   pecm check-eos SCENE.toml [--plugin FILE]... [--set KEY=VALUE]...
//   pecm list [SCENE.toml] [--plugin FILE]...
//   pecm keys [TABLE] [--markdown] [--plugin FILE]...
//   pecm exact SCENE.toml --t T [--n N] --out FILE.csv
//   pecm compare SCENE.toml --methods sph,pecm,... [--set KEY=VALUE]... [--out DIR]
//   pecm bench SCENE.toml --methods sph,... [--integrators LIST] [--ladder KEY=V1,V2,... |
//   --variant NAME:KEY=V;...]
//              [--repeat N] [--set KEY=VALUE]... [--out DIR]
//   pecm stress --methods LIST --scenes A.toml,... --axis KEY=V1,V2,... [--jobs N] [--out DIR]
//   pecm help [COMMAND]; pecm --version
// An option that does not apply to the command is refused (exit 2).
// Exit codes: 0 success, 2 bad input, 3 unstable or non-physical run, 130/143 stopped by
// SIGINT/SIGTERM (after a final snapshot), 1 anything else.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#ifdef PECM_WITH_MPI
#include <mpi.h>
#endif

#include "apps/Commands.hpp"
#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/run/Version.hpp"

namespace po = boost::program_options;

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onSignal(int signal) {
  gInterrupted = signal;
}

// Each command's usage line(s), in the order `pecm --help` lists them.
const std::vector<std::pair<std::string, std::string>> kCommands = {
    {"run",
     "run SCENE.toml [--method NAME] [--set KEY=VALUE]... [--out DIR] [--quiet] [--threads N]\n"
     "      [--restart FILE.h5] [--explain] [--strict]\n"
     "      (or run --restart FILE.h5 [--set KEY=VALUE]...: the scene recorded in FILE.h5)"},
    {"check", "check SCENE.toml [--method NAME] [--set KEY=VALUE]... [--strict]"},
    {"check-eos", "check-eos SCENE.toml [--plugin FILE]... [--set KEY=VALUE]..."},
    {"list", "list [SCENE.toml] [--plugin FILE]..."},
    {"keys", "keys [TABLE] [--markdown] [--plugin FILE]...   the scene keys (of one table)"},
    {"exact", "exact SCENE.toml --t T [--n N] --out FILE.csv [--method NAME] [--set KEY=VALUE]..."},
    {"compare",
     "compare SCENE.toml --methods sph,pecm,... [--set KEY=VALUE]... [--out DIR] [--strict]"},
    {"bench",
     "bench SCENE.toml --methods sph,... [--integrators scene,ssprk3-cfl,leapfrog,leapfrog-bins,\n"
     "        heun-euler-adaptive,bogacki-shampine-adaptive] [--ladder KEY=V1,V2,... | --variant "
     "NAME:KEY=V;KEY=V]...\n"
     "        [--ranks 1,2,4] [--repeat N] [--append] [--tag NAME] [--set ...] [--out DIR]"},
    {"stress",
     "stress --methods LIST --scenes A.toml,B.toml --axis KEY=V1,V2,... [--axis ...]\n"
     "        [--jobs N] [--timeout S] [--set ...] [--out DIR]"},
    {"help", "help [COMMAND]       this text, or one command's options"}};

// The commands each option applies to; any other command refuses it (exit 2).
const std::map<std::string, std::vector<std::string>> kOptionCommands = {
    {"method", {"run", "check", "exact"}},
    {"set", {"run", "check", "check-eos", "exact", "compare", "bench", "stress"}},
    {"out", {"run", "exact", "compare", "bench", "stress"}},
    {"quiet", {"run", "compare", "bench", "stress"}},
    {"explain", {"run"}},
    {"strict", {"run", "check", "compare"}},
    {"restart", {"run"}},
    {"t", {"exact"}},
    {"n", {"exact"}},
    {"methods", {"compare", "bench", "stress"}},
    {"integrators", {"bench"}},
    {"ladder", {"bench"}},
    {"variant", {"bench"}},
    {"repeat", {"bench"}},
    {"append", {"bench"}},
    {"tag", {"bench"}},
    {"ranks", {"bench"}},
    {"scenes", {"stress"}},
    {"axis", {"stress"}},
    {"jobs", {"stress"}},
    {"timeout", {"stress"}},
    {"threads", {"run", "compare", "bench", "stress"}},
    {"markdown", {"keys"}},
    {"force", {"run", "compare"}},
    {"plugin", {"list", "check-eos", "keys"}}};

bool applies(const std::string& option, const std::string& command) {
  const auto it = kOptionCommands.find(option);
  if (it == kOptionCommands.end()) return true;  // help, the scene
  return std::find(it->second.begin(), it->second.end(), command) != it->second.end();
}

std::string joined(const std::vector<std::string>& words, const std::string& prefix = "") {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + prefix + w;
  return out;
}

std::string usage() {
  std::string text =
      "usage: pecm <command> [options]   (pecm --version; pecm help COMMAND)\n"
      "commands:\n";
  for (const auto& [name, line] : kCommands) text += "  " + line + "\n";
  return text;
}

// One command's usage and the options it takes.
void printCommandHelp(const std::string& command, const po::options_description& all) {
  for (const auto& [name, line] : kCommands) {
    if (name == command) std::cout << "usage: pecm " << line << "\n";
  }
  po::options_description mine("options of pecm " + command);
  for (const auto& option : all.options()) {
    const std::string name = option->long_name();
    if (name != "scene" && (name == "help" || applies(name, command))) mine.add(option);
  }
  std::cout << mine;
}

bool knownCommand(const std::string& command) {
  for (const auto& entry : kCommands) {
    if (entry.first == command) return true;
  }
  return false;
}

// MPI for a program started by mpirun (docs/distributed.md): initialized before anything else
// and finalized when main returns. Only rank 0 writes to the terminal: every rank reaches the
// same result and the same errors (the run's collective decisions), and rank 0 says them once
// (PECM_RANK_OUTPUT=1 keeps every rank's output).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv) {
#ifdef PECM_WITH_MPI
    const bool launched =
        std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
    if (!launched) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    active_ = true;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    const char* keep = std::getenv("PECM_RANK_OUTPUT");
    if (rank != 0 && !(keep && std::string(keep) == "1")) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      close(null);
    }
#else
    (void)argc, (void)argv;
#endif
  }
  ~MpiSession() {
#ifdef PECM_WITH_MPI
    if (active_) MPI_Finalize();
#endif
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool active_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  const MpiSession mpi(argc, argv);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  if (command == "--version") {
    std::cout << "pecm " << pecm::programVersion() << "\nbuild: " << pecm::buildFlags() << "\n";
    return 0;
  }
  std::vector<std::string> names;
  for (const auto& entry : kCommands) names.push_back(entry.first);
  if (!knownCommand(command)) {
    std::cerr << "pecm: unknown command '" << command << "'. Valid commands: " << joined(names)
              << "\n"
              << usage();
    return 2;
  }
  pecm::CommandOptions options;
  std::string methods, integrators, ranks;
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("method", po::value<std::string>(&options.method),
                                                 "method (overrides run.method)")(
      "set", po::value<std::vector<std::string>>(&options.overrides)->composing(),
      "override a scene key: --set discretization.dx=2.5e-4")(
      "out", po::value<std::string>(&options.outDir)->default_value("results"), "output directory")(
      "quiet,q", po::bool_switch(&options.quiet), "no progress line")(
      "strict", po::bool_switch(&options.strict),
      "the plausibility warnings (density far from the EOS's, too few particles across a "
      "region, an hours-long run, ...) are errors (exit 2)")(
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
      "ranks", po::value<std::string>(&ranks),
      "comma-separated rank counts: each rung on each under mpirun (pecm bench)")(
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
      "load a plugin (pecm list, check-eos, keys)")(
      "force", po::bool_switch(&options.force),
      "replace DIR/<stem>.h5 written by another scene with the same name (pecm run, compare)")(
      "markdown", po::bool_switch(&options.markdown),
      "the whole reference as Markdown (docs/scene-reference.md)")(
      "scene", po::value<std::string>(&options.scene), "scene file");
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
    for (const auto& r : pecm::splitList(ranks)) {
      std::size_t end = 0;
      int count = 0;
      try {
        count = std::stoi(r, &end);
      } catch (const std::exception&) {
        end = 0;
      }
      if (end != r.size() || count < 1) {
        std::cerr << "pecm " << command << ": --ranks: '" << r
                  << "' is not a rank count (give positive integers: --ranks 1,2,4)\n";
        return 2;
      }
      options.ranks.push_back(count);
    }
    if (command == "help") {
      if (options.scene.empty()) {
        std::cout << usage();
        return 0;
      }
      if (!knownCommand(options.scene)) {
        std::cerr << "pecm help: unknown command '" << options.scene
                  << "'. Valid commands: " << joined(names) << "\n";
        return 2;
      }
      printCommandHelp(options.scene, desc);
      return 0;
    }
    if (vm.count("help")) {
      printCommandHelp(command, desc);
      return 0;
    }
    for (const auto& [name, value] : vm) {
      if (value.defaulted() || applies(name, command)) continue;
      std::vector<std::string> own;
      for (const auto& [option, commands] : kOptionCommands) {
        if (applies(option, command)) own.push_back(option);
      }
      std::cerr << "pecm " << command << ": --" << name << " does not apply to " << command
                << " (it is an option of " << joined(kOptionCommands.at(name)) << "); " << command
                << " takes " << (own.empty() ? std::string("no options") : joined(own, "--"))
                << " (pecm help " << command << ")\n";
      return 2;
    }
  } catch (const po::error& e) {
    std::cerr << "pecm " << command << ": " << e.what() << " (pecm help " << command << ")\n";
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
    if (command == "check-eos") return pecm::commandCheckEos(options);
    if (command == "list") return pecm::commandList(options);
    if (command == "keys") return pecm::commandKeys(options);
    if (command == "exact") return pecm::commandExact(options);
    if (command == "compare") return pecm::commandCompare(options);
    if (command == "bench") return pecm::commandBench(options);
    return pecm::commandStress(options);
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
