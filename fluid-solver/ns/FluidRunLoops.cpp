#include "fluid-solver/ns/FluidRunLoops.hpp"

#include "common/Log.hpp"
#include "common/fem/PetscSession.hpp"

#include <algorithm>

namespace systole::fluid::ns {

void logStep(const FluidRunner& runner, const StepReport& report) {
  if (fem::worldRank() != 0) return; // the ranks hold the same state: one log line per step
  const auto& q = runner.quality();
  log::info("t ", runner.solver().state().time, ": ", report.nonlinearIterations,
            " nonlinear / ", report.linearIterations, " linear iterations, ", report.seconds,
            " s; mesh min Jacobian ", q.minJacobian, ", min mean ratio ", q.minMeanRatio);
}

void runStandalone(FluidRunner& runner, double end) {
  if (fem::worldRank() == 0)
    log::info("navier-stokes: ", runner.solver().mesh().cellCount(), " cells, ",
              runner.solver().unknownCount(), " unknowns on ", fem::worldSize(), " MPI rank(s)");
  runner.writeOutput();
  while (runner.solver().state().time < end * (1 - 1e-12)) {
    const double t = runner.solver().state().time;
    const double dt = std::min(runner.settings().timeStep, end - t);
    runner.applyWallMotion(t + dt);
    logStep(runner, runner.step(dt));
    runner.writeOutput();
  }
}

} // namespace systole::fluid::ns
