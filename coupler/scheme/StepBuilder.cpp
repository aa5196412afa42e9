#include "StepBuilder.hpp"

#include "Stopwatch.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"

namespace systole::scheme {

protocol::Step buildStep(const config::Scene& scene, const std::vector<CouplingData>& data,
                         const std::string& participant, protocol::StepAction action, long window,
                         bool implicit, double& mappingSeconds) {
  protocol::Step step;
  step.action = action;
  step.writeCheckpoint = implicit && action == protocol::StepAction::NewWindow;
  step.window = window;
  step.windowSize = scene.time.window;
  if (action != protocol::StepAction::Finish) {
    Stopwatch mapping(mappingSeconds);
    for (const auto& d : data)
      if (d.settings.to == participant) step.data.push_back(d.mappedForReader());
  }
  return step;
}

void acceptAdvance(std::vector<CouplingData>& data, const std::string& participant,
                   const protocol::Advance& advance, long window) {
  if (advance.window != window)
    throw PeerError("participant '" + participant + "' completed window " +
                    std::to_string(advance.window + 1) + " while the coupler is in window " +
                    std::to_string(window + 1) + " (adapter and coupler out of step)");
  for (auto& d : data) {
    if (d.settings.from != participant) continue;
    const protocol::DataBlock* block = nullptr;
    for (const auto& b : advance.data)
      if (b.data == d.settings.data && b.mesh == d.settings.fromMesh) block = &b;
    if (!block)
      throw PeerError("participant '" + participant + "' did not send " + d.settings.data +
                      " on mesh " + d.settings.fromMesh + " in window " + std::to_string(window + 1));
    d.previousOutput = d.output;
    d.acceptFromWriter(*block, window);
  }
}

void reportUnconverged(const config::Scene& scene, long window, long maxIterations, long earlier) {
  const std::string what = "window " + std::to_string(window + 1) + " did not converge in " +
                           std::to_string(maxIterations) + " iterations";
  if (scene.coupling.abortOnMaxIterations)
    throw Error(what + " (coupling.on-max-iterations: abort); raise coupling.max-iterations "
                       "or use stronger relaxation");
  if (earlier < kLoggedUnconverged - 1)
    log::warning(what, "; moving on (coupling.on-max-iterations: continue)");
  else if (earlier == kLoggedUnconverged - 1)
    log::warning(what, "; moving on (coupling.on-max-iterations: continue); further unconverged "
                       "windows are not logged, iterations.csv and the run's summary count them");
}

RunStart startRun(const config::Scene& scene, const ImplicitControl* control) {
  RunStart start;
  start.windows = scene.time.windows;
  start.maxIterations = control ? scene.coupling.maxIterations : 1;
  start.report.windows = start.windows;
  if (control) start.report.measureNames = control->measureNames();
  return start;
}

bool finishIteration(ImplicitControl* control, WindowTimer& timer, long iteration, long maxIterations,
                     WindowReport& report,
                     const std::function<const Eigen::VectorXd&(std::size_t)>& reference,
                     const std::vector<std::size_t>& passOn, bool& converged) {
  timer.iterationDone();
  if (!control) return true; // explicit: one pass per window
  {
    Stopwatch convergence(timer.convergenceSeconds());
    converged = control->measure(iteration, report, reference);
  }
  if (converged || iteration >= maxIterations) return true;
  Stopwatch acceleration(timer.accelerationSeconds());
  control->accelerate(passOn);
  return false;
}

long endWindow(const config::Scene& scene, std::vector<CouplingData>& data, ImplicitControl* control,
               WindowReport& report, WindowObserver& observer, long window, long iterations,
               bool converged, long maxIterations, WindowTimer& timer, long unconverged) {
  if (!converged) reportUnconverged(scene, window, maxIterations, unconverged);
  if (control) {
    Stopwatch acceleration(timer.accelerationSeconds());
    control->windowDone(converged);
  }
  const bool linear = scene.coupling.predictor == config::CouplingSettings::Predictor::Linear;
  for (auto& d : data) {
    // The next window starts from the converged values (not from a relaxed guess), or from
    // their extrapolation; `olderConverged` then becomes this window's values.
    d.sent = d.output;
    if (linear && d.olderConverged.size() == d.output.size()) d.sent += d.output - d.olderConverged;
    if (linear) d.olderConverged = d.output;
  }
  report.window = window;
  report.time = static_cast<double>(window + 1) * scene.time.window;
  report.iterations = iterations;
  report.converged = converged;
  timer.finishWindow(report);
  observer.onWindow(report);
  return converged ? 0 : 1;
}

} // namespace systole::scheme
