#include "apps/ChildRun.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace pecm {

std::string ChildRun::field(const char* key) const {
  const auto it = result.find(key);
  return it == result.end() ? "" : it->second;
}

ChildRun runChild(const std::vector<std::string>& args, const std::filesystem::path& log,
                  double timeoutSeconds) {
  std::vector<std::string> argv = {"/proc/self/exe", "run"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (auto& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  ChildRun c;
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start a child process (pecm run)");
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
