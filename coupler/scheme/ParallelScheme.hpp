#pragma once
// Parallel (Jacobi) coupling of any number of participants, explicit or implicit: in every
// iteration all participants solve at once with the data of the previous iteration. With three
// or more participants this is the multi-coupling loop (e.g. fluid + solid + rigid bodies); any
// exchanged data may be accelerated, typically several together (displacement and force).
// Residual of every data: r = x~ - x, its output minus what its reader used.
#include "CouplingScheme.hpp"
#include "ImplicitControl.hpp"
#include "WindowTimer.hpp"

#include <optional>

namespace systole::scheme {

class ParallelScheme final : public CouplingScheme {
public:
  ParallelScheme(const config::Scene& scene, std::vector<CouplingData>& data, SchemeIo& io,
                 WindowObserver& observer);
  long run() override;

private:
  void sendAll(protocol::StepAction action, long window);

  const config::Scene& scene_;
  std::vector<CouplingData>& data_;
  SchemeIo& io_;
  WindowObserver& observer_;
  bool implicit_;
  WindowTimer timer_;
  std::optional<ImplicitControl> control_;
};

} // namespace systole::scheme
