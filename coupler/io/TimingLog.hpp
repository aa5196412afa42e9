#pragma once
// <output dir>/timing.csv: where each window's wall time went. One row per window, flushed at once
// so a run that dies keeps every finished window. Columns [s] but the first two:
//
//   window, iterations  as in iterations.csv
//   wall_s              the window's wall time on the coupler: from building its first Step to its
//                       end (every Advance in, convergence measured, acceleration done). The
//                       outputs written after a window (these files, watch points) are in none.
//   solve_<P>_s         participant P's solver: per Advance, the time its adapter measured from
//                       receiving the Step to sending that Advance (the solver's own work,
//                       subcycles included), summed over the window's iterations; for P on N
//                       ranks, per iteration its slowest rank.
//   mapping_s           the coupler mapping (and converting) the data it sends in Steps
//   acceleration_s      the coupler computing the next iterate (relaxation, quasi-Newton; without
//                       acceleration, passing the output on) and keeping its history at the
//                       window's end
//   convergence_s       the coupler measuring residuals and checking for divergence
//   waiting_s           the rest: wall_s - mapping_s - acceleration_s - convergence_s - the
//                       critical solve, at least 0. That is transfer (encoding, sending and
//                       decoding frames, latency), the coupler taking in data, and any time
//                       neither the coupler nor a solver on the critical path worked.
//
// The critical solve depends on the scheme:
//   serial schemes     the participants solve one after the other: it is the sum of the solve
//                      columns, so solve_*_s + mapping_s + acceleration_s + convergence_s +
//                      waiting_s = wall_s.
//   parallel schemes   the participants solve at the same time: it is, per iteration, the slowest
//                      participant's solve, summed over iterations (>= the largest solve column).
//                      The solve columns overlap, so all columns together exceed wall_s. The
//                      coupler also maps a participant's Step while those it sent before are
//                      solving, so waiting_s may be lower than the time nobody worked, by up to
//                      mapping_s.
#include "coupler/scheme/WindowReport.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace systole::io {

class TimingLog {
public:
  /// Creates (truncates) the file; throws Error naming the path when it cannot. `overlapping`:
  /// the scheme is parallel (the participants' solves overlap).
  TimingLog(const std::string& path, bool overlapping);
  void write(const scheme::WindowReport& report);

  long windows() const { return windows_; }
  double wallSeconds() const { return wall_; }
  const std::vector<std::string>& participants() const { return participants_; }
  /// Every column summed over the windows written.
  const scheme::WindowTiming& totals() const { return totals_; }
  bool overlapping() const { return overlapping_; }

  /// The totals as a split of the windows' wall time, for the coupler's summary, e.g.
  /// "time split over 10 windows (2.31 s): Fluid solve 1.41 s (0.141 s/window, 61 %), Solid
  /// solve ..., mapping ..., acceleration ..., convergence ..., waiting/transfer 0.14 s (...)".
  std::string split() const;

private:
  std::string path_;
  std::ofstream out_;
  bool overlapping_;
  bool headerWritten_ = false;
  long windows_ = 0;
  double wall_ = 0.0;
  std::vector<std::string> participants_;
  scheme::WindowTiming totals_;
};

} // namespace systole::io
