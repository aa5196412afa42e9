#include "CoupledRun.hpp"

#include "common/Log.hpp"
#include "common/runtime/CoupledRun.hpp"
#include "rigid-solver/model/Trajectory.hpp"
#include "systole/Participant.hpp"

namespace systole::rigid {
namespace {

// One step per window: Houbolt's history assumes a constant step, and the coupler holds the load
// constant over the window anyway (the loop's default step is the window's remainder).
class CoupledBodies : public runtime::CoupledModel {
public:
  CoupledBodies(RigidSystem& system, const RigidSettings& settings, TrajectoryWriter& writer)
      : system_(system), settings_(settings), writer_(writer), checkpoint_(system.state()),
        displacement_(system.displacements()) {}

  long windows() const { return windows_; }
  void save() override { checkpoint_ = system_.state(); }
  void restore() override { system_.setState(checkpoint_); }
  std::string inputName() const override {
    return settings_.model.coupledLoad == CoupledLoad::Traction ? "Traction" : "Pressure";
  }
  void setInputs(const std::vector<double>& values, double, double) override { load_ = values; }
  void step(double dt) override {
    system_.step(dt, load_);
    displacement_ = system_.displacements();
  }
  std::vector<runtime::CouplingData> outputs() const override { return {{"Displacement", displacement_}}; }
  void windowComplete(bool last) override {
    ++windows_;
    if (windows_ % settings_.outputEvery == 0 || last) writer_.write(system_);
    log::debug("window ", windows_, " t ", system_.time(), " first body angle ",
               system_.bodies().front().angle(), " rad");
  }

private:
  RigidSystem& system_;
  const RigidSettings& settings_;
  TrajectoryWriter& writer_;
  RigidSystem::State checkpoint_;
  std::vector<double> load_, displacement_;
  long windows_ = 0;
};

} // namespace

std::string missingSurfaceProblem(const RigidSettings& settings) {
  for (const BodyDefinition& body : settings.model.bodies)
    if (body.shape) return "";
  return "no body has a shape: a coupled run needs a surface to exchange loads and displacements "
         "on; add shape: {type: box, size: [...]} to a body (or run it with --standalone)";
}

void runCoupled(const runtime::SolverRun& run, const RigidSettings& settings,
                const std::string& outputDirectory) {
  RigidSystem system(settings.model);
  system.start(0.0, true);

  const std::string& mesh = run.entry.mesh;
  Participant participant(run.args.participant, run.args.scene);
  const std::vector<double> coordinates = system.initialCoordinates();
  std::vector<VertexID> ids(coordinates.size() / 3);
  participant.setMeshVertices(mesh, coordinates, ids);
  // The generated meshes are numbered like the coupler's ids (0-based, in order), so faces map
  // directly; the translation keeps working should ids ever be offset.
  std::vector<VertexID> quads, triangles;
  for (const auto& q : system.surface().quads)
    for (int i : q) quads.push_back(ids[i]);
  for (const auto& t : system.surface().triangles)
    for (int i : t) triangles.push_back(ids[i]);
  if (!quads.empty()) participant.setMeshQuads(mesh, quads);
  if (!triangles.empty()) participant.setMeshTriangles(mesh, triangles);

  TrajectoryWriter writer(outputDirectory, system);
  writer.write(system);
  CoupledBodies bodies(system, settings, writer);
  runtime::runCoupled(participant, bodies, mesh, ids);
  log::info("finished ", bodies.windows(), " windows; trajectories in ", outputDirectory);
}

} // namespace systole::rigid
