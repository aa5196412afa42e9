#pragma once
// Runs a program as a child process and measures it the way /usr/bin/time -v does: wall time,
// and peak resident memory from wait4's rusage (ru_maxrss). Both codes of the benchmark run
// through this, so they are measured the same way.
#include <string>
#include <vector>

namespace systole::bench {

struct ChildResult {
  int exitCode = -1;     ///< 128 + signal when killed
  double seconds = 0;    ///< wall time
  double cpuSeconds = 0; ///< user + system time of the child (robust on a shared machine)
  double peakMiB = 0;    ///< ru_maxrss of the child
};

/// Runs argv[0] (searched on PATH) in `directory` with stdout and stderr to `logFile`, and
/// `environment` entries ("NAME=value") added. Throws std::runtime_error if it cannot start.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& directory,
                     const std::string& logFile, const std::vector<std::string>& environment);

} // namespace systole::bench
