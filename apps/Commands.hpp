#pragma once
// The pecm subcommands. Each returns the process exit code; bad input throws InputError.
#include <csignal>
#include <string>
#include <vector>

namespace pecm {

struct CommandOptions {
  std::string scene;
  std::string method;
  std::string outDir = "results";
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  bool outGiven = false;  // --out was on the command line
  double time = -1.0;     // pecm exact --t
  long samples = 1000;    // pecm exact --n
  bool quiet = false;
  bool progress = false;
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

int commandRun(const CommandOptions& options);
int commandCheck(const CommandOptions& options);
int commandList(const CommandOptions& options);
int commandExact(const CommandOptions& options);

}  // namespace pecm
