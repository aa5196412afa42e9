#pragma once
// Serial (Gauss–Seidel) coupling of two participants, explicit or implicit.
//
// Per window: the first participant solves with what the second wrote, then the second solves
// with what the first just wrote. Implicit: repeat the window (checkpoint protocol) until every
// convergence measure holds or max-iterations is reached; the second participant's data can be
// relaxed/accelerated before the first reads it again. Explicit: each window once.
//
// Residuals: for data of the second participant r = x~ - x (its output minus the value the first
// used, the fixed-point residual); for data of the first, the change of its output since the
// previous iteration.
#include "CouplingScheme.hpp"
#include "ImplicitControl.hpp"
#include "WindowTimer.hpp"

#include <optional>

namespace systole::scheme {

class SerialScheme final : public CouplingScheme {
public:
  SerialScheme(const config::Scene& scene, std::vector<CouplingData>& data, SchemeIo& io,
               WindowObserver& observer);
  long run() override;

private:
  void send(const std::string& participant, protocol::StepAction action, long window);
  void receive(const std::string& participant, long window);

  const config::Scene& scene_;
  std::vector<CouplingData>& data_;
  SchemeIo& io_;
  WindowObserver& observer_;
  std::string first_, second_;
  bool implicit_;
  WindowTimer timer_;
  std::optional<ImplicitControl> control_;
};

} // namespace systole::scheme
