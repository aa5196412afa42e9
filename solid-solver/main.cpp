// systole-solid: the solid participant.
//
//   systole-solid --scene FILE --participant NAME [--check]     coupled run (or check the scene)
//   systole-solid --standalone FILE [--participant NAME] [--output DIR] [--check]
//                                                               solid-fe alone, prescribed loads
// Under mpirun -np N, solid-fe partitions its cells over the N ranks (linear-solver: petsc).
//
// Models (participants.NAME.model):
//  - tube-wall-1d (solid-solver/TubeWallParticipant.hpp): the wall of the 1D elastic tube,
//    Pressure in, CrossSectionLength out; coupled only;
//  - solid-fe: nonlinear finite elements on a gmsh mesh (solid-solver/fe). Coupled
//    (solid-solver/SolidFeParticipant.hpp) it reads settings.interface's data — Pressure [Pa]
//    (follower, -p n da on the deformed surface), Traction [Pa] (a Cauchy traction: force per
//    DEFORMED area, ∫ N t da, as a fluid writes it) or Force [N; N/m in 2D] (nodal forces added
//    as they are, e.g. from convert: pressure-to-force) — and writes Displacement. The scene's
//    own loads.surface tractions stay dead loads per reference area. --standalone runs it with
//    the loads of its settings.
// The command line, --check, the output directory and the exit codes (0 success, 1 run-time
// error, 2 configuration error) are the solvers' common runtime (common/runtime/SolverMain.hpp).
#include "common/fem/PetscSession.hpp"
#include "common/Log.hpp"
#include "common/runtime/SolverMain.hpp"
#include "solid-solver/SolidFeParticipant.hpp"
#include "solid-solver/TubeWallParticipant.hpp"
#include "solid-solver/fe/SolidFeCase.hpp"

namespace {

using namespace systole;

void runSolidFe(const runtime::SolverRun& run) {
  log::setTag(run.args.participant + ":" + std::to_string(fem::worldRank()));
  auto settings = solid::SolidFeSettings::fromScene(run.scene, run.args.participant,
                                                    !run.args.standalone);
  settings.outputDir = run.outputDirectory(settings.outputDir);
  if (run.args.check) return;
  if (run.args.standalone) {
    solid::SolidFeCase problem(settings);
    solid::runStandalone(problem);
  } else {
    solid::runSolidFeCoupled(run, settings);
  }
}

} // namespace

int main(int argc, char** argv) {
  return runtime::solverMain(argc, argv, "systole-solid", [](const runtime::SolverRun& run) {
    if (run.entry.model == "solid-fe" || run.args.standalone) {
      runSolidFe(run);
      return;
    }
    const auto settings = solid::TubeWall1dSettings::fromScene(run.scene, run.args.participant);
    if (!run.args.check) solid::runTubeWallCoupled(run, settings);
  });
}
