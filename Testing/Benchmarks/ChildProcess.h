#pragma once
// Runs a command as a child process with a time limit, its output into files: how the sweep
// tells an exit from a crash (a signal) or a hang (the limit), as a user's shell would see it.
#include <filesystem>
#include <string>
#include <vector>

namespace tagmesh::sweep {

struct ChildResult {
  int exitCode = -1;  ///< -1 when it did not exit (signal or time limit)
  int signal = 0;     ///< the signal that ended it, 0 if none
  bool timedOut = false;
  double seconds = 0;
  std::vector<std::string> stderrLines; ///< non-empty lines of its standard error
};

/// argv[0] is the program path. stdout and stderr go to `logPrefix`.out / .err.
ChildResult runChild(const std::vector<std::string>& argv, double timeoutSeconds,
                     const std::filesystem::path& logPrefix);

/// "exit 2", "signal 6 (Aborted)", "timed out after 600 s".
std::string describeEnd(const ChildResult& r);

} // namespace tagmesh::sweep
