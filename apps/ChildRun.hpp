#pragma once
// `pecm run` as a child process of this program (/proc/self/exe), its output in a log file:
// the whole process's wall time and peak memory (wait4's ru_maxrss), its exit code, the
// key=value pairs of its `result:` line and its last error line. Used by pecm bench and
// pecm stress.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pecm {

struct ChildRun {
  int status = -1;  // exit code; 128 + signal if a signal ended it; -1 if it timed out
  bool timedOut = false;
  double wall = 0.0;                          // s
  long peakKb = 0;                            // ru_maxrss
  std::map<std::string, std::string> result;  // the key=value pairs of its result: line
  std::string lastError;                      // its last "error: " or "unstable: " line
  std::string field(const char* key) const;   // a result value, or "" if absent
};

// Runs `pecm run ARGS...`; a child still running after timeoutSeconds (> 0) is killed.
ChildRun runChild(const std::vector<std::string>& args, const std::filesystem::path& log,
                  double timeoutSeconds = 0.0);

}  // namespace pecm
