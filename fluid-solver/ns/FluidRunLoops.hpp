#pragma once
// The two ways systole-fluid runs a FluidRunner: standalone to an end time with the prescribed
// wall motion, or coupled through the adapter. The coupled loop is a template over the coupling
// object (systole::Participant in systole-fluid, a scripted fake in the tests), so the window
// bookkeeping — checkpoints, repeated windows, output at completed windows only — is tested
// without a coupler.
#include "fluid-solver/ns/FluidRunner.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace systole::fluid::ns {

/// One log line per step (rank 0): iterations, time, mesh quality.
void logStep(const FluidRunner& runner, const StepReport& report);

/// Steps of settings().timeStep (the last one cut to `end`) from the runner's time to `end` [s],
/// applying the wall motion; output at t = 0 and after every step.
void runStandalone(FluidRunner& runner, double end);

/// The coupled run on the adapter mesh `mesh`: registers the interface vertices (and in 3D their
/// triangles), writes settings().interfaceData, reads Displacement, checkpoints and restores for
/// repeated windows, and writes the output at every completed window. `Coupling` has
/// systole::Participant's methods; vertex ids are std::int32_t (systole::VertexID).
template <class Coupling>
void runCoupled(Coupling& participant, FluidRunner& runner, const std::string& mesh) {
  using VertexId = std::int32_t;
  const FluidSceneSettings& settings = runner.settings();
  const std::string written = dataName(settings.interfaceData);
  const std::vector<double> coordinates = runner.interfaceCoordinates();
  std::vector<VertexId> ids(coordinates.size() / 3);
  participant.setMeshVertices(mesh, coordinates, ids);
  // The interface faces, for the coupler's nearest-projection and pressure-to-force, oriented
  // out of the fluid: triangles in 3D, edges (vertex-id pairs) in 2D.
  std::vector<VertexId> faces;
  for (int k : runner.interfaceFacets()) faces.push_back(ids[k]);
  if (runner.solver().mesh().dim == 3) participant.setMeshTriangles(mesh, faces);
  else participant.setMeshEdges(mesh, faces);
  std::vector<double> displacement(3 * ids.size(), 0.0);
  if (participant.requiresInitialData())
    participant.writeData(mesh, written, ids, runner.interfaceData());
  participant.initialize();
  FluidRunner::Checkpoint saved = runner.checkpoint();
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) saved = runner.checkpoint();
    const double remaining = participant.getMaxTimeStepSize();
    // The window's remainder, unless the setting is smaller; a remainder only a rounding error
    // above the setting is taken whole, so no sliver step follows.
    const double dt = remaining <= settings.timeStep * (1 + 1e-9) ? remaining : settings.timeStep;
    participant.readData(mesh, "Displacement", ids, dt, displacement);
    runner.setInterfaceDisplacement(displacement);
    logStep(runner, runner.step(dt));
    participant.writeData(mesh, written, ids, runner.interfaceData());
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint()) runner.restore(saved);
    else if (participant.isTimeWindowComplete()) runner.writeOutput();
  }
  participant.finalize();
}

} // namespace systole::fluid::ns
