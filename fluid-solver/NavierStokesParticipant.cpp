#include "fluid-solver/NavierStokesParticipant.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"
#include "common/runtime/SceneVocabulary.hpp"
#include "fluid-solver/ns/FluidRunLoops.hpp"
#include "systole/Participant.hpp"

#include <cstdint>
#include <type_traits>

namespace systole::fluid {

// ns::runCoupled passes vertex ids as std::int32_t.
static_assert(std::is_same_v<VertexID, std::int32_t>);

namespace {

// Everything the run checks before it meshes: the settings, the mesh file (gmsh only logs a
// missing one), the interface of a coupled run, the end time of a standalone one. Recorded
// first, so FluidSceneSettings::read throws them together with its own.
ns::FluidSceneSettings readChecked(const runtime::SolverRun& run) {
  const SceneParticipant& entry = run.entry;
  runtime::readMeshFile(entry.settings, run.args.scene).requireExisting();
  if (!run.args.standalone && !entry.settings.child("interface").present())
    entry.settings.error("a coupled navier-stokes participant needs interface: {group: NAME}");
  const double end = run.args.standalone
                         ? run.scene.child("time").requiredNumber("end", yaml::Range::positive())
                         : 0.0;
  auto settings = ns::FluidSceneSettings::read(entry.settings, entry.model, run.args.scene, entry.mesh);
  settings.endTime = end;
  if (!settings.outputDir.empty()) settings.outputDir = run.outputDirectory(settings.outputDir);
  return settings;
}

} // namespace

void runNavierStokes(const runtime::SolverRun& run) {
  const ns::FluidSceneSettings settings = readChecked(run);
  if (run.args.check) return;
  if (run.args.standalone) {
    ns::FluidRunner runner(settings);
    ns::runStandalone(runner, settings.endTime);
    return;
  }
  // Each rank would register the whole interface with the coupler: not supported yet.
  if (fem::worldSize() > 1)
    run.refuseMode("runs coupled on one rank only; remove its 'ranks:' setting (several ranks "
                   "work with --standalone)");
  ns::FluidRunner runner(settings);
  Participant participant(run.args.participant, run.args.scene);
  ns::runCoupled(participant, runner, run.entry.mesh);
}

} // namespace systole::fluid
