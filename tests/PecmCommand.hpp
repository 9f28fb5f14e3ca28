#pragma once
// Test helper: runs the built pecm program with arguments (stderr joined to stdout) and returns
// its exit code and output. `prefix` goes before the program (e.g. "timeout -s TERM 2 ").
// runShell runs any command line.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pecm::test {

struct CommandResult {
  int code;
  std::string output;
};

// Runs a shell command line (stderr joined to stdout).
inline CommandResult runShell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

inline CommandResult runPecm(const std::string& args, const std::string& prefix = "") {
  return runShell(prefix + std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm " + args);
}

}  // namespace pecm::test
