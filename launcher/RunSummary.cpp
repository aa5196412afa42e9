#include "RunSummary.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace systole::launcher {

void RunSummary::addProgress(const Progress& p) { windows_[p.window] = Window{p.iterations, p.converged}; }

void RunSummary::addProcess(std::string name, std::optional<ExitStatus> status, std::string note) {
  processes_.push_back({std::move(name), status, std::move(note)});
}

long RunSummary::windowsDone() const {
  if (summary_) return summary_->windows;
  return static_cast<long>(windows_.size());
}

long RunSummary::totalIterations() const {
  if (summary_) return summary_->iterations;
  long total = 0;
  for (const auto& [number, window] : windows_) total += window.iterations;
  return total;
}

long RunSummary::unconvergedWindows() const {
  if (summary_) return summary_->unconverged;
  return static_cast<long>(std::count_if(windows_.begin(), windows_.end(), [](const auto& w) { return !w.second.converged; }));
}

std::string RunSummary::format(const std::string& scene, long plannedWindows, double wallSeconds,
                               const std::string& outputDir, const std::string& verdict) const {
  std::ostringstream out;
  char number[64];
  long done = windowsDone();
  out << "scene " << scene << ": " << verdict << '\n';
  out << "  windows       " << done << " of " << plannedWindows << '\n';
  std::snprintf(number, sizeof number, "%.1f", done > 0 ? static_cast<double>(totalIterations()) / static_cast<double>(done) : 0.0);
  out << "  iterations    " << totalIterations() << " total, " << number << " per window\n";
  out << "  unconverged   " << unconvergedWindows() << (unconvergedWindows() == 1 ? " window\n" : " windows\n");
  std::snprintf(number, sizeof number, "%.1f", wallSeconds);
  out << "  wall time     " << number << " s";
  if (summary_) {
    std::snprintf(number, sizeof number, "%.1f", summary_->wall);
    out << " (coupler " << number << " s)";
  }
  out << '\n';
  if (timing_) out << timingText();
  out << "  output        " << outputDir << '\n';
  std::size_t width = 14; // the label column above
  for (const auto& p : processes_) width = std::max(width, p.name.size() + 2);
  for (const auto& p : processes_) {
    out << "  " << p.name << std::string(width - p.name.size(), ' ')
        << (p.status ? p.status->describe() : std::string("did not start"));
    if (!p.note.empty()) out << " (" << p.note << ")";
    out << '\n';
  }
  return out.str();
}

std::string RunSummary::timingText() const {
  const Timing& t = *timing_;
  std::vector<std::pair<std::string, double>> parts;
  for (const auto& [name, seconds] : t.solves) parts.emplace_back(name + " solve", seconds);
  parts.insert(parts.end(), {{"mapping", t.mapping}, {"acceleration", t.acceleration},
                             {"convergence", t.convergence}, {"waiting/transfer", t.waiting}});
  const auto share = [&](double seconds) { return t.wall > 0 ? 100.0 * seconds / t.wall : 0.0; };
  char text[160];
  std::snprintf(text, sizeof text, "  time split    over %ld windows, %.3g s: ", t.windows, t.wall);
  std::string out = text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::snprintf(text, sizeof text, "%s%s %.0f %%", i ? ", " : "", parts[i].first.c_str(), share(parts[i].second));
    out += text;
  }
  if (t.overlapping) out += " (parallel scheme: the solves overlap, so the shares may add up to more than 100 %)";
  out += '\n';
  std::size_t width = 0;
  for (const auto& part : parts) width = std::max(width, part.first.size());
  for (const auto& [name, seconds] : parts) {
    std::snprintf(text, sizeof text, "%-*s  %9.3g s  %9.3g s/window  %3.0f %%", static_cast<int>(width), name.c_str(),
                  seconds, t.windows > 0 ? seconds / static_cast<double>(t.windows) : 0.0, share(seconds));
    out += "                  " + std::string(text) + '\n';
  }
  return out;
}

} // namespace systole::launcher
