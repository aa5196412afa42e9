#include "WindowTimer.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace systole::scheme {

WindowTimer::WindowTimer(std::vector<std::string> participants, bool overlapping)
    : participants_(std::move(participants)), overlapping_(overlapping) {
  startWindow();
}

void WindowTimer::startWindow() {
  timing_ = WindowTiming{};
  timing_.solveSeconds.assign(participants_.size(), 0.0);
  iteration_.assign(participants_.size(), 0.0);
  start_ = Clock::now();
}

void WindowTimer::solved(const std::string& participant, double seconds) {
  const auto at = std::find(participants_.begin(), participants_.end(), participant);
  assert(at != participants_.end() && "schemes only await participants of coupling.order");
  if (at == participants_.end()) return;
  const auto i = static_cast<std::size_t>(at - participants_.begin());
  timing_.solveSeconds[i] += seconds;
  iteration_[i] += seconds;
}

void WindowTimer::iterationDone() {
  timing_.criticalSolveSeconds += overlapping_
                                      ? *std::max_element(iteration_.begin(), iteration_.end())
                                      : std::accumulate(iteration_.begin(), iteration_.end(), 0.0);
  std::fill(iteration_.begin(), iteration_.end(), 0.0);
}

void WindowTimer::finishWindow(WindowReport& report) {
  report.wallSeconds = std::chrono::duration<double>(Clock::now() - start_).count();
  const double accounted = timing_.mappingSeconds + timing_.accelerationSeconds +
                           timing_.convergenceSeconds + timing_.criticalSolveSeconds;
  // Below 0 only by measurement noise (clocks of other hosts), or where a parallel scheme maps for
  // one participant while another already solves: nobody waited then.
  timing_.waitingSeconds = std::max(0.0, report.wallSeconds - accounted);
  report.participants = participants_;
  report.timing = timing_;
}

} // namespace systole::scheme
