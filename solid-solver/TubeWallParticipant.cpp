#include "solid-solver/TubeWallParticipant.hpp"

#include "common/Log.hpp"
#include "common/runtime/CoupledRun.hpp"
#include "systole/Participant.hpp"

namespace systole::solid {
namespace {

// The wall has no state: a checkpoint is empty, a step a pointwise evaluation.
class CoupledWall : public runtime::CoupledModel {
public:
  CoupledWall(const TubeWall1d& wall, int vertices)
      : wall_(wall), pressure_(vertices, wall.settings().wall.pressure),
        area_(vertices, wall.settings().wall.area) {}

  void save() override {}
  void restore() override {}
  std::string inputName() const override { return "Pressure"; }
  void setInputs(const std::vector<double>& values, double, double) override { pressure_ = values; }
  void step(double dt) override {
    wall_.solve(pressure_, area_);
    log::debug("step ", ++steps_, " dt ", dt, " area at rank's first vertex ", area_.front(),
               " at its last ", area_.back());
  }
  std::vector<runtime::CouplingData> outputs() const override { return {{"CrossSectionLength", area_}}; }

private:
  TubeWall1d wall_;
  std::vector<double> pressure_, area_;
  long steps_ = 0;
};

} // namespace

void runTubeWallCoupled(const runtime::SolverRun& run, const TubeWall1dSettings& settings) {
  // On N ranks (participants.NAME.ranks) the wall is really split: the tube law is pointwise, so
  // each rank owns a contiguous share of the (outlet-first) vertex list and solves only that,
  // with no MPI between the ranks. The coupler joins the shares in rank order: the 1-rank mesh.
  const runtime::LaunchedRank place = runtime::launchedRank();
  const TubeWall1d wall(settings);
  const int total = wall.vertexCount();
  const auto [first, n] = place.shareOf(total);
  const std::vector<double> x = wall.vertexPositions();
  std::vector<double> coordinates;
  coordinates.reserve(3 * n);
  for (int j = first; j < first + n; ++j)
    coordinates.insert(coordinates.end(), {x[total - 1 - j], wall.law().radius(), 0.0});
  CoupledWall model(wall, n);

  Participant participant(run.args.participant, run.args.scene, place.rank, place.size);
  std::vector<VertexID> ids(n);
  participant.setMeshVertices(run.entry.mesh, coordinates, ids);
  runtime::runCoupled(participant, model, run.entry.mesh, ids);
}

} // namespace systole::solid
