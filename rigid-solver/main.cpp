// systole-rigid: rigid bodies (model rigid-6dof) as a coupled participant or on their own.
//
//   systole-rigid --scene FILE --participant NAME [--check]        coupled (through the coupler)
//   systole-rigid --standalone FILE [--participant NAME] [--output DIR] [--check]
//                                                                   prescribed loads, no coupler
//
// Coupled: registers the bodies' surfaces as the participant's mesh, reads Pressure (or Traction)
// at its vertices, writes the rigid Displacement of every vertex; one rigid step per window.
// Standalone: reads only scene, time, output.dir and participants.NAME of the scene and steps
// with Δt = time.window. Both write trajectory-<body>.csv into the run directory
// ($SYSTOLE_OUTPUT_DIR, else output.dir, else out/<scene>; --output DIR standalone).
// The command line, --check and the exit codes (0 success, 1 run-time error, 2 configuration
// error) are the solvers' common runtime (common/runtime/SolverMain.hpp).
#include "CoupledRun.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/runtime/SolverMain.hpp"
#include "rigid-solver/model/Standalone.hpp"

namespace {

using namespace systole;

void runStandalone(const runtime::SolverRun& run) {
  auto standalone = rigid::loadStandalone(run.args.scene, run.args.participant);
  if (!run.args.output.empty()) standalone.outputDirectory = run.args.output;
  if (run.args.check) return;
  const auto summary = rigid::runStandalone(standalone);
  log::info("standalone: ", summary.steps, " steps of ", standalone.timeStep, " s to t = ",
            summary.endTime, " s");
  for (const auto& file : summary.files) log::info("wrote ", file);
}

void runCoupled(const runtime::SolverRun& run) {
  const auto settings = rigid::RigidSettings::fromScene(run.scene, run.args.participant);
  if (const std::string problem = rigid::missingSurfaceProblem(settings); !problem.empty())
    throw ConfigError(run.scene.file() + ": participants." + run.args.participant +
                      ".settings.bodies: " + problem);
  if (run.args.check) return;
  rigid::runCoupled(run, settings, run.runDirectory.path());
}

} // namespace

int main(int argc, char** argv) {
  return runtime::solverMain(argc, argv, "systole-rigid", [](const runtime::SolverRun& run) {
    if (run.args.standalone) runStandalone(run);
    else runCoupled(run);
  });
}
