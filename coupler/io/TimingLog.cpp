#include "TimingLog.hpp"

#include "common/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace systole::io {

TimingLog::TimingLog(const std::string& path, bool overlapping)
    : path_(path), out_(path), overlapping_(overlapping) {
  if (!out_) throw Error("cannot write " + path + ": " + std::strerror(errno));
  out_.precision(10); // as iterations.csv: the same wall_s
}

void TimingLog::write(const scheme::WindowReport& r) {
  const scheme::WindowTiming& t = r.timing;
  if (!headerWritten_) {
    out_ << "window,iterations,wall_s";
    for (const auto& p : r.participants) out_ << ",solve_" << p << "_s";
    out_ << ",mapping_s,acceleration_s,convergence_s,waiting_s\n";
    headerWritten_ = true;
    participants_ = r.participants;
    totals_.solveSeconds.assign(participants_.size(), 0.0);
  }
  out_ << r.window + 1 << ',' << r.iterations << ',' << r.wallSeconds;
  for (double s : t.solveSeconds) out_ << ',' << s;
  out_ << ',' << t.mappingSeconds << ',' << t.accelerationSeconds << ',' << t.convergenceSeconds
       << ',' << t.waitingSeconds << '\n';
  out_.flush();
  if (!out_) throw Error("writing " + path_ + " failed (disk full?)");

  ++windows_;
  wall_ += r.wallSeconds;
  for (std::size_t i = 0; i < t.solveSeconds.size() && i < totals_.solveSeconds.size(); ++i)
    totals_.solveSeconds[i] += t.solveSeconds[i];
  totals_.mappingSeconds += t.mappingSeconds;
  totals_.accelerationSeconds += t.accelerationSeconds;
  totals_.convergenceSeconds += t.convergenceSeconds;
  totals_.criticalSolveSeconds += t.criticalSolveSeconds;
  totals_.waitingSeconds += t.waitingSeconds;
}

std::string TimingLog::split() const {
  char text[160];
  std::snprintf(text, sizeof text, "time split over %ld windows (%.3g s): ", windows_, wall_);
  std::string out = text;
  const auto part = [&](const std::string& name, double seconds, bool last = false) {
    std::snprintf(text, sizeof text, "%s %.3g s (%.3g s/window, %.0f %%)%s", name.c_str(), seconds,
                  windows_ > 0 ? seconds / static_cast<double>(windows_) : 0.0,
                  wall_ > 0 ? 100 * seconds / wall_ : 0.0, last ? "" : ", ");
    out += text;
  };
  for (std::size_t i = 0; i < participants_.size(); ++i)
    part(participants_[i] + " solve", totals_.solveSeconds[i]);
  part("mapping", totals_.mappingSeconds);
  part("acceleration", totals_.accelerationSeconds);
  part("convergence", totals_.convergenceSeconds);
  part("waiting/transfer", totals_.waitingSeconds, true);
  if (overlapping_)
    out += " (parallel scheme: the solves overlap, so the shares may add up to more than 100 %)";
  return out;
}

} // namespace systole::io
