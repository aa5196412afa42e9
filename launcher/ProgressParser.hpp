#pragma once
// The coupler's machine-readable stdout lines, parsed into structs. The format is
//   @systole <kind> key=value ...
// with kinds `listening` (one bare address), `progress`, `timing` and `summary`. Keys may come in any order;
// unknown keys are ignored so the coupler can add fields without breaking older launchers. A line
// that starts with "@systole" but is unknown or malformed becomes an Unrecognized value that says
// why; the launcher then prints it as is. Nothing in here throws on input.
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace systole::launcher {

/// `@systole listening tcp://127.0.0.1:PORT`
struct Listening {
  std::string address;
};

/// `@systole progress window=K windows=N time=T iterations=I converged=0|1`; one per finished
/// window. `iterations` is the iteration count of window K, `time` the end time of window K [s].
struct Progress {
  long window = 0;
  long windows = 0;
  double time = 0.0;
  long iterations = 0;
  bool converged = true;
};

/// `@systole summary windows=N iterations=TOTAL unconverged=U wall=SECONDS`; once, at the end.
struct Summary {
  long windows = 0;
  long iterations = 0;
  long unconverged = 0;
  double wall = 0.0; ///< the coupler's wall time [s]
};

/// `@systole timing windows=N wall=S solve.<P>=S ... mapping=S acceleration=S convergence=S
/// waiting=S overlapping=0|1`; once, before the summary: the totals of the coupler's timing.csv
/// (coupler/io/TimingLog.hpp defines the parts) [s]. `overlapping`: a parallel scheme, whose
/// solves overlap.
struct Timing {
  long windows = 0;
  double wall = 0.0; ///< the windows' wall time, summed
  std::vector<std::pair<std::string, double>> solves; ///< per participant, in the line's order
  double mapping = 0.0, acceleration = 0.0, convergence = 0.0, waiting = 0.0;
  bool overlapping = false;
};

/// An "@systole" line we could not use; `reason` names the first problem.
struct Unrecognized {
  std::string reason;
};

/// Any other line: plain log output.
struct PlainLine {};

using CouplerLine = std::variant<PlainLine, Listening, Progress, Timing, Summary, Unrecognized>;

class ProgressParser {
public:
  static CouplerLine parse(std::string_view line);
};

} // namespace systole::launcher
