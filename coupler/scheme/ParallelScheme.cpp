#include "ParallelScheme.hpp"

#include "SerialScheme.hpp"
#include "StepBuilder.hpp"
#include "common/Error.hpp"

namespace systole::scheme {

using protocol::StepAction;

ParallelScheme::ParallelScheme(const config::Scene& scene, std::vector<CouplingData>& data,
                               SchemeIo& io, WindowObserver& observer)
    : scene_(scene), data_(data), io_(io), observer_(observer),
      implicit_(config::isImplicit(scene.coupling.scheme)), timer_(scene.coupling.order, true) {
  if (implicit_) control_.emplace(scene, data, [](std::size_t) { return true; });
}

void ParallelScheme::sendAll(StepAction action, long window) {
  for (const auto& p : scene_.coupling.order)
    io_.sendStep(p, buildStep(scene_, data_, p, action, window, implicit_, timer_.mappingSeconds()));
}

long ParallelScheme::run() {
  auto [windows, maxIterations, report] = startRun(scene_, control_ ? &*control_ : nullptr);
  long unconverged = 0;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < data_.size(); ++i) all.push_back(i);
  const auto reference = [&](std::size_t i) -> const Eigen::VectorXd& { return data_[i].sent; };

  for (long window = 0; window < windows; ++window) {
    // The window's wall time includes mapping its first Steps.
    timer_.startWindow();
    if (control_) control_->startWindow(window);
    sendAll(StepAction::NewWindow, window);
    bool converged = !implicit_;
    long iteration = 0;
    while (true) {
      ++iteration;
      // Everyone is solving now; collect in order (the transport watches all of them meanwhile).
      try {
        for (const auto& p : scene_.coupling.order) {
          const protocol::Advance advance = io_.awaitAdvance(p);
          timer_.solved(p, advance.solveSeconds);
          acceptAdvance(data_, p, advance, window);
        }
      } catch (const PeerError& e) {
        if (control_) control_->explainFailure(e, iteration);
        throw;
      }
      if (finishIteration(control_ ? &*control_ : nullptr, timer_, iteration, maxIterations, report,
                          reference, all, converged))
        break;
      sendAll(StepAction::RepeatWindow, window);
    }
    unconverged += endWindow(scene_, data_, control_ ? &*control_ : nullptr, report, observer_,
                             window, iteration, converged, maxIterations, timer_, unconverged);
  }
  sendAll(StepAction::Finish, windows);
  return unconverged;
}

std::unique_ptr<CouplingScheme> makeScheme(const config::Scene& scene,
                                           std::vector<CouplingData>& data, SchemeIo& io,
                                           WindowObserver& observer) {
  if (config::isSerial(scene.coupling.scheme))
    return std::make_unique<SerialScheme>(scene, data, io, observer);
  return std::make_unique<ParallelScheme>(scene, data, io, observer);
}

} // namespace systole::scheme
