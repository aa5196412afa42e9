#include "SerialScheme.hpp"

#include "StepBuilder.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"

#include <chrono>

namespace systole::scheme {

using protocol::StepAction;

SerialScheme::SerialScheme(const config::Scene& scene, std::vector<CouplingData>& data,
                           SchemeIo& io, WindowObserver& observer)
    : scene_(scene), data_(data), io_(io), observer_(observer),
      first_(scene.coupling.order.at(0)), second_(scene.coupling.order.at(1)),
      implicit_(config::isImplicit(scene.coupling.scheme)) {
  if (implicit_)
    control_.emplace(scene, data, [&](std::size_t i) { return data_[i].settings.from == second_; });
}

protocol::Step SerialScheme::stepFor(const std::string& participant, StepAction action,
                                     long window) const {
  return buildStep(scene_, data_, participant, action, window, implicit_);
}

void SerialScheme::receive(const std::string& participant, long window) {
  acceptAdvance(data_, participant, io_.awaitAdvance(participant), window);
  // The second participant reads the first's data right away; the other direction waits for
  // the convergence check (and acceleration).
  if (participant == first_)
    for (auto& d : data_)
      if (d.settings.from == first_) d.sent = d.output;
}

long SerialScheme::run() {
  using Clock = std::chrono::steady_clock;
  const long windows = scene_.time.windows;
  const long maxIterations = implicit_ ? scene_.coupling.maxIterations : 1;
  long unconverged = 0;
  WindowReport report;
  report.windows = windows;
  if (control_) report.measureNames = control_->measureNames();
  std::vector<std::size_t> secondsData;
  for (std::size_t i = 0; i < data_.size(); ++i)
    if (data_[i].settings.from == second_) secondsData.push_back(i);
  const auto reference = [&](std::size_t i) -> const Eigen::VectorXd& {
    return data_[i].settings.from == second_ ? data_[i].sent : data_[i].previousOutput;
  };

  io_.sendStep(first_, stepFor(first_, StepAction::NewWindow, 0));
  for (long window = 0; window < windows; ++window) {
    const auto start = Clock::now();
    if (control_) control_->startWindow(window);
    bool converged = !implicit_;
    long iteration = 0;
    while (true) {
      ++iteration;
      try {
        receive(first_, window);
        io_.sendStep(second_, stepFor(second_, iteration == 1 ? StepAction::NewWindow
                                                              : StepAction::RepeatWindow,
                                      window));
        receive(second_, window);
      } catch (const PeerError& e) {
        if (control_) control_->explainFailure(e, iteration);
        throw;
      }
      if (control_) converged = control_->measure(iteration, report, reference);
      if (!implicit_ || converged || iteration >= maxIterations) break;
      control_->accelerate(secondsData);
      io_.sendStep(first_, stepFor(first_, StepAction::RepeatWindow, window));
    }
    unconverged += endWindow(scene_, data_, control_ ? &*control_ : nullptr, report, observer_,
                             window, iteration, converged, maxIterations,
                             std::chrono::duration<double>(Clock::now() - start).count(), unconverged);

    const bool last = window + 1 == windows;
    io_.sendStep(first_, stepFor(first_, last ? StepAction::Finish : StepAction::NewWindow,
                                 window + 1));
    if (last) io_.sendStep(second_, stepFor(second_, StepAction::Finish, window + 1));
  }
  return unconverged;
}

} // namespace systole::scheme
