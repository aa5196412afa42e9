#pragma once
#include <string>
#include <vector>

namespace systole::scheme {

/// Where one window's wall time went (io/TimingLog.hpp defines each part for the user) [s].
struct WindowTiming {
  /// Per participant (coupling.order): the solve times its Advances reported, summed over the
  /// window's iterations; each the solver's time from receiving a Step to sending the Advance that
  /// ends its part (subcycles included), for N ranks the slowest rank's.
  std::vector<double> solveSeconds;
  double mappingSeconds = 0.0;      ///< mapping and converting data for the Steps (buildStep)
  double accelerationSeconds = 0.0; ///< computing the next iterate, and the history at window end
  double convergenceSeconds = 0.0;  ///< measuring the residuals (divergence checks included)
  /// The solves on the window's critical path: per iteration the sum of the participants' solves
  /// (serial schemes: one after the other) or the slowest one (parallel: all at once).
  double criticalSolveSeconds = 0.0;
  /// wallSeconds - mapping - acceleration - convergence - critical solve, at least 0.
  double waitingSeconds = 0.0;
};

/// What happened in one time window; the daemon turns it into iterations.csv, timing.csv, watch
/// points and a progress line.
struct WindowReport {
  long window = 0;        ///< 0-based
  long windows = 0;       ///< total in the run
  double time = 0.0;      ///< simulated time at the window's end [s]
  long iterations = 0;
  bool converged = true;  ///< explicit windows count as converged
  std::vector<std::string> measureNames; ///< e.g. "Pressure_relative"
  std::vector<double> residuals;         ///< last residual of each measure
  /// Wall time of this window: from building its first Step to its end (convergence measured,
  /// acceleration history kept), before its outputs are written.
  double wallSeconds = 0.0;
  std::vector<std::string> participants; ///< coupling.order: the order of timing.solveSeconds
  WindowTiming timing;
};

class WindowObserver {
public:
  virtual ~WindowObserver() = default;
  virtual void onWindow(const WindowReport& report) = 0;
};

} // namespace systole::scheme
