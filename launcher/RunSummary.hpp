#pragma once
// What a run achieved, gathered while it runs and printed once at the end. The coupler's own
// summary line wins when it sent one; otherwise the numbers come from the progress lines seen, so
// a run that failed halfway still reports how far it got.
#include "ExitStatus.hpp"
#include "ProgressParser.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace systole::launcher {

class RunSummary {
public:
  void addProgress(const Progress& progress);
  void setSummary(const Summary& summary) { summary_ = summary; }
  void setTiming(const Timing& timing) { timing_ = timing; }
  /// `note` explains a status the launcher caused, e.g. "stopped by the launcher".
  void addProcess(std::string name, std::optional<ExitStatus> status, std::string note = {});

  long windowsDone() const;
  long totalIterations() const;
  long unconvergedWindows() const;

  /// Multi-line text, e.g.
  ///   scene elastic-tube-1d: finished
  ///     windows       100 of 100
  ///     iterations    1234 total, 12.3 per window
  ///     ...
  ///     time split    over 100 windows, 21.2 s: Fluid solve 61 %, Solid solve 30 %, ..., waiting/transfer 6 %
  ///                     Fluid solve         12.9 s    0.129 s/window    61 %
  ///                     ...
  std::string format(const std::string& scene, long plannedWindows, double wallSeconds, const std::string& outputDir,
                     const std::string& verdict) const;

private:
  struct Window {
    long iterations = 0;
    bool converged = true;
  };
  struct Process {
    std::string name;
    std::optional<ExitStatus> status;
    std::string note;
  };
  std::map<long, Window> windows_; ///< by window number; a repeated report replaces the first
  /// The time split block (format()'s "time split" lines).
  std::string timingText() const;

  std::optional<Summary> summary_;
  std::optional<Timing> timing_;
  std::vector<Process> processes_;
};

} // namespace systole::launcher
