#pragma once
// Pieces every scheme uses to talk to participants: the Step a participant gets (its read data,
// mapped), taking in an Advance, and what to do with a window that did not converge.
#include "CouplingData.hpp"
#include "ImplicitControl.hpp"
#include "WindowReport.hpp"
#include "WindowTimer.hpp"
#include "common/protocol/Messages.hpp"

#include <vector>

namespace systole::scheme {

/// The Step `participant` gets; the time spent mapping its read data is added to `mappingSeconds`.
protocol::Step buildStep(const config::Scene& scene, const std::vector<CouplingData>& data,
                         const std::string& participant, protocol::StepAction action, long window,
                         bool implicit, double& mappingSeconds);
/// Copies the participant's written data into `output` (previous output kept), after checking
/// window, presence, size and finiteness. Throws PeerError/DataError naming the participant.
void acceptAdvance(std::vector<CouplingData>& data, const std::string& participant,
                   const protocol::Advance& advance, long window);
/// Warns, or throws Error when the scene says on-max-iterations: abort. Only the first
/// kLoggedUnconverged windows are logged (`earlier` = unconverged windows before this one): a run
/// that never converges would otherwise log every window, and each line wakes the launcher.
/// iterations.csv and the run's summary count them all.
inline constexpr long kLoggedUnconverged = 3;
void reportUnconverged(const config::Scene& scene, long window, long maxIterations, long earlier);
/// What every scheme's run starts from: the windows, the iterations a window may take (1 for
/// explicit schemes, `control` null) and the report it fills window by window.
struct RunStart {
  long windows = 0;
  long maxIterations = 1;
  WindowReport report;
};
RunStart startRun(const config::Scene& scene, const ImplicitControl* control);
/// Closes iteration `iteration` (1-based) the same way in every scheme, once every participant's
/// Advance is in: times it, measures convergence against `reference` (ImplicitControl::measure)
/// and returns true when the window is over (explicit schemes, `control` null: after one
/// iteration; implicit: converged, or max-iterations reached). Otherwise accelerates the data for
/// the next iteration (`passOn` as in ImplicitControl::accelerate) and returns false.
/// `converged` is set when the window converged.
bool finishIteration(ImplicitControl* control, WindowTimer& timer, long iteration, long maxIterations,
                     WindowReport& report,
                     const std::function<const Eigen::VectorXd&(std::size_t)>& reference,
                     const std::vector<std::size_t>& passOn, bool& converged);
/// Ends a window the same way in every scheme: unconverged handling, acceleration bookkeeping
/// (`control` may be null for explicit schemes; timed as acceleration), the next window starting
/// from the converged values (not from a relaxed guess; coupling.predictor: linear extrapolates
/// them from the last two windows), the window's timing, and the report.
/// `unconverged`: windows that did not converge before this one. Returns 1 if this window did not
/// converge.
long endWindow(const config::Scene& scene, std::vector<CouplingData>& data, ImplicitControl* control,
               WindowReport& report, WindowObserver& observer, long window, long iterations,
               bool converged, long maxIterations, WindowTimer& timer, long unconverged);

} // namespace systole::scheme
