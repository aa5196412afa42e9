#include "fluid-solver/NavierStokesParticipant.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/fem/PetscSession.hpp"
#include "fluid-solver/ns/FluidRunner.hpp"
#include "systole/Participant.hpp"

#include <algorithm>

namespace systole::fluid {
namespace {

void logStep(const ns::FluidRunner& runner, const ns::StepReport& report) {
  if (fem::worldRank() != 0) return; // the ranks hold the same state: one log line per step
  const auto& q = runner.quality();
  log::info("t ", runner.solver().state().time, ": ", report.nonlinearIterations,
            " nonlinear / ", report.linearIterations, " linear iterations, ", report.seconds,
            " s; mesh min Jacobian ", q.minJacobian, ", min mean ratio ", q.minMeanRatio);
}

} // namespace

void runNavierStokesStandalone(const std::string& scenePath, const SceneParticipant& entry,
                               const yaml::Settings& scene) {
  const auto settings = ns::FluidSceneSettings::read(entry.settings, entry.model, scenePath);
  const double end = scene.child("time").requiredNumber("end", yaml::Range::positive());
  scene.errors().throwIfAny();
  ns::FluidRunner runner(settings);
  if (fem::worldRank() == 0)
    log::info("navier-stokes: ", runner.solver().mesh().cellCount(), " cells, ",
              runner.solver().unknownCount(), " unknowns on ", fem::worldSize(), " MPI rank(s)");
  runner.writeOutput();
  while (runner.solver().state().time < end * (1 - 1e-12)) {
    const double t = runner.solver().state().time;
    const double dt = std::min(settings.timeStep, end - t);
    runner.applyWallMotion(t + dt);
    logStep(runner, runner.step(dt));
    runner.writeOutput();
  }
}

void runNavierStokesCoupled(const std::string& scenePath, const std::string& name,
                            const SceneParticipant& entry, const yaml::Settings& scene, bool check) {
  (void)scene;
  const auto settings = ns::FluidSceneSettings::read(entry.settings, entry.model, scenePath);
  if (settings.interfaceGroup.empty())
    entry.settings.error("a coupled navier-stokes participant needs interface: {group: NAME}");
  entry.settings.errors().throwIfAny();
  if (check) return;
  // Each rank would register the whole interface with the coupler: not supported yet.
  if (fem::worldSize() > 1)
    throw ConfigError(scenePath + ": participant '" + name + "' (navier-stokes) runs coupled on one "
                      "rank only; remove its 'ranks:' setting (several ranks work with --standalone)");
  ns::FluidRunner runner(settings);
  const std::string mesh = entry.mesh;
  const std::string out = settings.writeTraction ? "Traction" : "Pressure";
  const int dataSize = settings.writeTraction ? 3 : 1;

  Participant participant(name, scenePath);
  const std::vector<double> coordinates = runner.interfaceCoordinates();
  std::vector<VertexID> ids(coordinates.size() / 3);
  participant.setMeshVertices(mesh, coordinates, ids);
  std::vector<double> displacement(3 * ids.size(), 0.0);
  auto written = [&] {
    return settings.writeTraction ? runner.interfaceTraction() : runner.interfacePressure();
  };
  if (participant.requiresInitialData()) participant.writeData(mesh, out, ids, written());
  (void)dataSize;
  participant.initialize();
  ns::FluidRunner::Checkpoint saved = runner.checkpoint();
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) saved = runner.checkpoint();
    const double remaining = participant.getMaxTimeStepSize();
    const double dt = remaining <= settings.timeStep * (1 + 1e-9) ? remaining : settings.timeStep;
    participant.readData(mesh, "Displacement", ids, dt, displacement);
    runner.setInterfaceDisplacement(displacement);
    logStep(runner, runner.step(dt));
    participant.writeData(mesh, out, ids, written());
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint()) runner.restore(saved);
    else if (participant.isTimeWindowComplete()) runner.writeOutput();
  }
  participant.finalize();
}

} // namespace systole::fluid
