#include "apps/ChildRun.hpp"

#include <fcntl.h>
#include <link.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace pecm {

namespace {

// What runChild starts: this program, or the copy made by useProgramCopy and its environment.
struct ChildProgram {
  std::string path = "/proc/self/exe";
  std::vector<std::string> environment;  // empty: this process's environ
};

ChildProgram& childProgram() {
  static ChildProgram program;
  return program;
}

int collectPecmLibrary(dl_phdr_info* info, size_t, void* data) {
  const std::filesystem::path path = info->dlpi_name ? info->dlpi_name : "";
  if (path.filename().string().rfind("libpecm_", 0) == 0) {
    static_cast<std::vector<std::filesystem::path>*>(data)->push_back(path);
  }
  return 0;
}

}  // namespace

std::filesystem::path useProgramCopy(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> libraries;
  dl_iterate_phdr(collectPecmLibrary, &libraries);
  fs::create_directories(dir / "lib");
  const auto overwrite = fs::copy_options::overwrite_existing;
  const fs::path program = fs::absolute(dir / "pecm");
  fs::copy_file("/proc/self/exe", program, overwrite);
  fs::permissions(program, fs::perms::owner_all, fs::perm_options::add);
  for (const auto& lib : libraries) fs::copy_file(lib, dir / "lib" / lib.filename(), overwrite);
  ChildProgram& child = childProgram();
  child.path = program.string();
  child.environment.clear();
  const char* old = std::getenv("LD_LIBRARY_PATH");
  child.environment.push_back("LD_LIBRARY_PATH=" + fs::absolute(dir / "lib").string() +
                              (old && *old ? ":" + std::string(old) : ""));
  for (char** e = environ; *e; ++e) {
    if (std::string(*e).rfind("LD_LIBRARY_PATH=", 0) != 0) child.environment.push_back(*e);
  }
  return program;
}

std::string ChildRun::field(const char* key) const {
  const auto it = result.find(key);
  return it == result.end() ? "" : it->second;
}

ChildRun runChild(const std::vector<std::string>& args, const std::filesystem::path& log,
                  double timeoutSeconds, int ranks) {
  ChildProgram& program = childProgram();
  std::vector<std::string> argv = {program.path, "run"};
  std::vector<std::string> environment = program.environment;
  if (ranks > 0) {
    // (mpirun's ranks would read /proc/self/exe as their own launcher's.)
    argv.front() = std::filesystem::canonical(argv.front()).string();
    argv.insert(argv.begin(),
                {"mpirun", "-n", std::to_string(ranks), "--bind-to", "none", "--oversubscribe"});
    if (environment.empty()) {
      for (char** e = environ; *e; ++e) environment.push_back(*e);
    }
    auto add = [&](const std::string& name, const std::string& value) {
      for (const auto& e : environment) {
        if (e.rfind(name + "=", 0) == 0) return;
      }
      environment.push_back(name + "=" + value);
    };
    if (geteuid() == 0) {
      add("OMPI_ALLOW_RUN_AS_ROOT", "1");
      add("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    }
    add("OMP_WAIT_POLICY", "passive");
  }
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (auto& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::vector<char*> cenv;
  for (auto& e : environment) cenv.push_back(e.data());
  cenv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  ChildRun c;
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int rc = posix_spawnp(&pid, argv.front().c_str(), &actions, nullptr, cargs.data(),
                              environment.empty() ? environ : cenv.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start a child process (" + argv.front() + ")");
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  int status = 0;
  rusage usage{};
  if (timeoutSeconds > 0.0) {
    while (wait4(pid, &status, WNOHANG, &usage) == 0) {
      if (elapsed() > timeoutSeconds) {
        kill(pid, SIGKILL);
        wait4(pid, &status, 0, &usage);
        c.timedOut = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } else {
    wait4(pid, &status, 0, &usage);
  }
  c.wall = elapsed();
  c.peakKb = usage.ru_maxrss;
  if (c.timedOut) {
    c.status = -1;
  } else {
    c.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("result: ", 0) == 0) {
      std::stringstream words(line.substr(8));
      for (std::string w; words >> w;) {
        const auto eq = w.find('=');
        if (eq != std::string::npos) c.result[w.substr(0, eq)] = w.substr(eq + 1);
      }
    } else if (line.rfind("error: ", 0) == 0 || line.rfind("unstable: ", 0) == 0) {
      c.lastError = line;
    }
  }
  return c;
}

}  // namespace pecm
