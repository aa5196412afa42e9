#pragma once
// Measures where a window's wall time goes, for WindowReport::timing: the schemes tell it when a
// window starts and ends, each Advance's solve time and the end of each iteration; the coupler's
// own work is timed with Stopwatch on its counters.
#include "WindowReport.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace systole::scheme {

class WindowTimer {
public:
  /// `participants`: the order of solveSeconds. `overlapping`: they solve at the same time
  /// (parallel schemes), so an iteration's critical solve is its slowest, not the sum.
  WindowTimer(std::vector<std::string> participants, bool overlapping);

  const std::vector<std::string>& participants() const { return participants_; }
  /// Resets the counters; the window's wall time starts now.
  void startWindow();
  /// One Advance of `participant` reported `seconds` of solving. Unknown names are a bug.
  void solved(const std::string& participant, double seconds);
  /// Every Advance of the iteration is in: its critical solve counts.
  void iterationDone();

  double& mappingSeconds() { return timing_.mappingSeconds; }
  double& accelerationSeconds() { return timing_.accelerationSeconds; }
  double& convergenceSeconds() { return timing_.convergenceSeconds; }

  /// The window ends now: sets report.wallSeconds, report.participants and report.timing
  /// (waiting: the rest of the wall time).
  void finishWindow(WindowReport& report);

private:
  using Clock = std::chrono::steady_clock;
  std::vector<std::string> participants_;
  bool overlapping_;
  WindowTiming timing_;
  std::vector<double> iteration_; ///< solves of the current iteration, per participant
  Clock::time_point start_;
};

} // namespace systole::scheme
