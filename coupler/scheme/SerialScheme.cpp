#include "SerialScheme.hpp"

#include "StepBuilder.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"

namespace systole::scheme {

using protocol::StepAction;

SerialScheme::SerialScheme(const config::Scene& scene, std::vector<CouplingData>& data,
                           SchemeIo& io, WindowObserver& observer)
    : scene_(scene), data_(data), io_(io), observer_(observer),
      first_(scene.coupling.order.at(0)), second_(scene.coupling.order.at(1)),
      implicit_(config::isImplicit(scene.coupling.scheme)), timer_({first_, second_}, false) {
  if (implicit_)
    control_.emplace(scene, data, [&](std::size_t i) { return data_[i].settings.from == second_; });
}

void SerialScheme::send(const std::string& participant, StepAction action, long window) {
  io_.sendStep(participant, buildStep(scene_, data_, participant, action, window, implicit_,
                                      timer_.mappingSeconds()));
}

void SerialScheme::receive(const std::string& participant, long window) {
  const protocol::Advance advance = io_.awaitAdvance(participant);
  timer_.solved(participant, advance.solveSeconds);
  acceptAdvance(data_, participant, advance, window);
  // The second participant reads the first's data right away; the other direction waits for
  // the convergence check (and acceleration).
  if (participant == first_)
    for (auto& d : data_)
      if (d.settings.from == first_) d.sent = d.output;
}

long SerialScheme::run() {
  auto [windows, maxIterations, report] = startRun(scene_, control_ ? &*control_ : nullptr);
  long unconverged = 0;
  std::vector<std::size_t> secondsData;
  for (std::size_t i = 0; i < data_.size(); ++i)
    if (data_[i].settings.from == second_) secondsData.push_back(i);
  const auto reference = [&](std::size_t i) -> const Eigen::VectorXd& {
    return data_[i].settings.from == second_ ? data_[i].sent : data_[i].previousOutput;
  };

  for (long window = 0; window < windows; ++window) {
    // The window's wall time includes mapping its first Step.
    timer_.startWindow();
    if (control_) control_->startWindow(window);
    send(first_, StepAction::NewWindow, window);
    bool converged = !implicit_;
    long iteration = 0;
    while (true) {
      ++iteration;
      try {
        receive(first_, window);
        send(second_, iteration == 1 ? StepAction::NewWindow : StepAction::RepeatWindow, window);
        receive(second_, window);
      } catch (const PeerError& e) {
        if (control_) control_->explainFailure(e, iteration);
        throw;
      }
      if (finishIteration(control_ ? &*control_ : nullptr, timer_, iteration, maxIterations, report,
                          reference, secondsData, converged))
        break;
      send(first_, StepAction::RepeatWindow, window);
    }
    unconverged += endWindow(scene_, data_, control_ ? &*control_ : nullptr, report, observer_,
                             window, iteration, converged, maxIterations, timer_, unconverged);
  }
  send(first_, StepAction::Finish, windows);
  send(second_, StepAction::Finish, windows);
  return unconverged;
}

} // namespace systole::scheme
