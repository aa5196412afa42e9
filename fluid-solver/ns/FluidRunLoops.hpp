#pragma once
// The two ways systole-fluid runs a FluidRunner: standalone to an end time with the prescribed
// wall motion, or coupled through the adapter with the solvers' one coupled loop
// (common/runtime/CoupledRun.hpp; a scripted fake stands in for the adapter in the tests).
#include "common/runtime/CoupledRun.hpp"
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

/// The fluid's side of the coupled loop (common/runtime/CoupledRun.hpp): reads Displacement,
/// writes settings().interfaceData, checkpoints the flow and mesh state, output at every
/// completed window.
class CoupledFluid : public runtime::CoupledModel {
public:
  explicit CoupledFluid(FluidRunner& runner) : runner_(runner), saved_(runner.checkpoint()) {}
  void save() override { saved_ = runner_.checkpoint(); }
  void restore() override { runner_.restore(saved_); }
  double stepSize(double remaining) const override {
    return runtime::stepWithin(remaining, runner_.settings().timeStep);
  }
  std::string inputName() const override { return "Displacement"; }
  void setInputs(const std::vector<double>& values, double, double) override {
    runner_.setInterfaceDisplacement(values);
  }
  void step(double dt) override { logStep(runner_, runner_.step(dt)); }
  std::vector<runtime::CouplingData> outputs() const override {
    return {{dataName(runner_.settings().interfaceData), runner_.interfaceData()}};
  }
  void windowComplete(bool) override { runner_.writeOutput(); }

private:
  FluidRunner& runner_;
  FluidRunner::Checkpoint saved_;
};

/// The coupled run on the adapter mesh `mesh`: registers the interface vertices (and their
/// triangles in 3D, edges in 2D), then runtime::runCoupled with CoupledFluid. `Coupling` has
/// systole::Participant's methods; vertex ids are std::int32_t (systole::VertexID).
template <class Coupling>
void runCoupled(Coupling& participant, FluidRunner& runner, const std::string& mesh) {
  using VertexId = std::int32_t;
  const std::vector<double> coordinates = runner.interfaceCoordinates();
  std::vector<VertexId> ids(coordinates.size() / 3);
  participant.setMeshVertices(mesh, coordinates, ids);
  // The interface faces, for the coupler's nearest-projection and pressure-to-force, oriented
  // out of the fluid: triangles in 3D, edges (vertex-id pairs) in 2D.
  std::vector<VertexId> faces;
  for (int k : runner.interfaceFacets()) faces.push_back(ids[k]);
  if (runner.solver().mesh().dim == 3) participant.setMeshTriangles(mesh, faces);
  else participant.setMeshEdges(mesh, faces);
  CoupledFluid model(runner);
  runtime::runCoupled(participant, model, mesh, ids);
}

} // namespace systole::fluid::ns
