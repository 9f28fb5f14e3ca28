#pragma once
// `pecm run` as a child process of this program (/proc/self/exe, or the private copy made by
// useProgramCopy), its output in a log file: the whole process's wall time and peak memory
// (wait4's ru_maxrss), its exit code, the key=value pairs of its `result:` line and its last
// error line. Used by pecm bench and pecm stress.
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

// Copies this program and the pecm libraries it loaded into DIR (DIR/pecm, DIR/lib/) and makes
// runChild start that copy, with DIR/lib first on LD_LIBRARY_PATH: a map or a ladder that runs
// for hours keeps running the program it started with when the build tree is rebuilt under it
// (a child started from /proc/self/exe would load the rebuilt libraries). Call before any child
// starts; returns the copy's path.
std::filesystem::path useProgramCopy(const std::filesystem::path& dir);

// Runs `pecm run ARGS...`; a child still running after timeoutSeconds (> 0) is killed. With
// ranks > 0 it runs on that many ranks, `mpirun -n RANKS --bind-to none --oversubscribe pecm
// run ARGS...` (mpirun from PATH; as root with OMPI_ALLOW_RUN_AS_ROOT, and OMP_WAIT_POLICY =
// passive unless set, docs/distributed.md): the wall time is mpirun's, the peak memory the
// largest rank's.
ChildRun runChild(const std::vector<std::string>& args, const std::filesystem::path& log,
                  double timeoutSeconds = 0.0, int ranks = 0);

}  // namespace pecm
