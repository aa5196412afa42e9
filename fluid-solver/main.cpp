// systole-fluid: the fluid participant.
//
//   systole-fluid --scene FILE --participant NAME [--check]
//   systole-fluid --standalone FILE [--participant NAME] [--output DIR] [--check]
//
// Models: tube-1d (fluid-solver/Tube1dParticipant.hpp: CrossSectionLength in, Pressure out,
// coupled only), navier-stokes and stokes (fluid-solver/NavierStokesParticipant.hpp:
// Displacement in, Pressure, Traction or Force out; --standalone runs one with its prescribed
// wall motion to the scene's time.end, no coupler). The command line, --check, the output
// directory and the exit codes (0 success, 1 run-time error, 2 configuration error) are the
// solvers' common runtime (common/runtime/SolverMain.hpp).
#include "common/runtime/SolverMain.hpp"
#include "fluid-solver/NavierStokesParticipant.hpp"
#include "fluid-solver/Tube1dParticipant.hpp"

int main(int argc, char** argv) {
  using namespace systole;
  return runtime::solverMain(argc, argv, "systole-fluid", [](const runtime::SolverRun& run) {
    if (run.entry.model == "navier-stokes" || run.entry.model == "stokes") {
      fluid::runNavierStokes(run);
      return;
    }
    if (run.args.standalone)
      run.refuseMode("--standalone runs the navier-stokes and stokes models only");
    const auto settings = fluid::Tube1dSettings::fromScene(run.scene, run.args.participant);
    if (!run.args.check) fluid::runTube1dCoupled(run, settings);
  });
}
