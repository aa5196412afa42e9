#include "fluid-solver/Tube1dParticipant.hpp"

#include "common/Log.hpp"
#include "common/runtime/CoupledRun.hpp"
#include "common/transport/MpiEngine.hpp"
#include "fluid-solver/model/Tube1d.hpp"
#include "systole/Participant.hpp"

#include <mpi.h>

#include <algorithm>

namespace systole::fluid {
namespace {

// On N ranks (participants.NAME.ranks: N, started under mpirun) each rank registers, writes and
// reads a contiguous share of the tube's vertices, in order, so the coupler's whole mesh is the
// 1-rank mesh. The 1D Newton solve couples every cell to its neighbours and takes well under a
// millisecond for the benchmark's 100 cells, so it is not split: every rank gathers the whole
// area (MPI_Allgatherv) and solves the whole tube redundantly, with the same inputs in the same
// order, hence bitwise the 1-rank results.
struct Shares {
  std::vector<int> counts, firsts; ///< of every rank, for MPI_Allgatherv
  int first = 0, count = 0;        ///< this rank's
  Shares(int total, runtime::LaunchedRank place) : counts(place.size), firsts(place.size) {
    for (int r = 0; r < place.size; ++r) {
      const auto share = runtime::LaunchedRank{r, place.size}.shareOf(total);
      firsts[r] = share.first;
      counts[r] = share.count;
    }
    first = firsts[place.rank];
    count = counts[place.rank];
  }
};

class CoupledTube : public runtime::CoupledModel {
public:
  CoupledTube(const Tube1dSettings& settings, runtime::LaunchedRank place)
      : settings_(settings), fluid_(settings), shares_(fluid_.vertexCount(), place),
        ranks_(place.size), checkpoint_(fluid_.state()), windowStart_(fluid_.state()),
        area_(fluid_.vertexCount(), settings.wall.area),
        areaAtWindowEnd_(fluid_.vertexCount()), pressure_(shares_.count, settings.wall.pressure) {}

  /// This rank's share of the vertices, 3 coordinates each.
  std::vector<double> coordinates() const {
    const std::vector<double> x = fluid_.vertexPositions();
    std::vector<double> result;
    result.reserve(3 * shares_.count);
    for (int i = shares_.first; i < shares_.first + shares_.count; ++i)
      result.insert(result.end(), {x[i], 0.0, 0.0});
    return result;
  }

  void save() override { checkpoint_ = fluid_.state(); }
  void restore() override { fluid_.setState(checkpoint_); }
  double stepSize(double remaining) const override {
    return runtime::stepWithin(remaining, settings_.timeStep);
  }
  std::string inputName() const override { return "CrossSectionLength"; }
  // The coupler sends the area at the window's end.
  double inputTime(double, double remaining) const override { return remaining; }

  // Fluid steps may be shorter than the window (`time-step`). Holding the window end's area for
  // every substep would make all but the first a rigid-tube step, whose pressure answers a
  // wider tube with a *higher* pressure: a positive coupling eigenvalue that no
  // under-relaxation can damp (tried: diverges for any ω). So the area is interpolated linearly
  // in time from the window start, as the wall actually moves.
  void setInputs(const std::vector<double>& own, double dt, double remaining) override {
    if (ranks_ > 1)
      MPI_Allgatherv(own.data(), shares_.count, MPI_DOUBLE, areaAtWindowEnd_.data(),
                     shares_.counts.data(), shares_.firsts.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    else
      areaAtWindowEnd_ = own;
    if (dt == remaining) {
      area_ = areaAtWindowEnd_; // the window's last step: exactly the coupled value
      return;
    }
    const double elapsed = fluid_.state().time - windowStart_.time;
    const double fraction = (elapsed + dt) / (elapsed + remaining);
    for (std::size_t i = 0; i < area_.size(); ++i)
      area_[i] = windowStart_.area[i] + fraction * (areaAtWindowEnd_[i] - windowStart_.area[i]);
  }

  void step(double dt) override {
    const int iterations = fluid_.step(dt, area_);
    const auto& p = fluid_.state().pressure;
    std::copy(p.data() + shares_.first, p.data() + shares_.first + shares_.count, pressure_.begin());
    log::debug("t ", fluid_.state().time, " dt ", dt, ": ", iterations,
               " Newton iterations, inlet pressure ", p[0], ", outlet pressure ",
               p[fluid_.vertexCount() - 1]);
  }
  std::vector<runtime::CouplingData> outputs() const override { return {{"Pressure", pressure_}}; }
  void windowComplete(bool) override { windowStart_ = fluid_.state(); }

private:
  Tube1dSettings settings_;
  Tube1d fluid_;
  Shares shares_;
  int ranks_;
  FlowState checkpoint_, windowStart_;
  std::vector<double> area_, areaAtWindowEnd_, pressure_;
};

} // namespace

void runTube1dCoupled(const runtime::SolverRun& run, const Tube1dSettings& settings) {
  runtime::LaunchedRank place = runtime::launchedRank();
  if (place.size > 1) {
    transport::MpiEngine::instance(); // MPI_Init_thread(MULTIPLE); finalised by the adapter
    MPI_Comm_rank(MPI_COMM_WORLD, &place.rank);
  }
  CoupledTube model(settings, place);
  const std::vector<double> coordinates = model.coordinates();
  Participant participant(run.args.participant, run.args.scene, place.rank, place.size);
  std::vector<VertexID> ids(coordinates.size() / 3);
  participant.setMeshVertices(run.entry.mesh, coordinates, ids);
  runtime::runCoupled(participant, model, run.entry.mesh, ids);
}

} // namespace systole::fluid
