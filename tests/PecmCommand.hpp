#pragma once
// Test helper: runs the built pecm program with arguments (stderr joined to stdout) and returns
// its exit code and output. `prefix` goes before the program (e.g. "timeout -s TERM 2 ").
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pecm::test {

struct CommandResult {
  int code;
  std::string output;
};

inline CommandResult runPecm(const std::string& args, const std::string& prefix = "") {
  const std::string cmd =
      prefix + std::string(PECM_TEST_BINARY_DIR) + "/bin/pecm " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

}  // namespace pecm::test
