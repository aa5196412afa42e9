// systole-fluid: the fluid participant.
//
//   systole-fluid --scene FILE --participant NAME [--check]
//   systole-fluid --standalone FILE [--participant NAME]
//
// Models: tube-1d (below), navier-stokes and stokes (fluid-solver/NavierStokesParticipant.hpp:
// Displacement in, Pressure, Traction or Force out; --standalone runs one with its prescribed wall
// motion to the scene's time.end, no coupler).
//
// tube-1d: the flow in the 1D elastic-tube benchmark as a coupled participant.
// Reads CrossSectionLength (the wall's cross-section area, name inherited from preCICE) on its
// mesh, solves the tube-1d fluid for the new time level and writes Pressure. Implicit coupling
// schemes repeat windows, so the flow state is checkpointed at each window start. --check
// validates this participant's part of the scene and exits.
// Exit codes: 0 success, 1 run-time error (systole::Error), 2 configuration error
// (systole::guardedMain).
//
// Vertices are (x_i, 0, 0) on the tube axis, inlet first; the solid lists its vertices in the
// opposite order, so data always pass through the coupler's mapping.
#include "common/Error.hpp"
#include "common/GuardedMain.hpp"
#include "common/Log.hpp"
#include "common/transport/MpiEngine.hpp"
#include "fluid-solver/NavierStokesParticipant.hpp"
#include "fluid-solver/model/Tube1d.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "systole/Participant.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct CommandLine {
  std::string scene, participant;
  bool check = false;
  bool standalone = false;
};

const char* const kUsage = "usage: systole-fluid --scene FILE --participant NAME [--check] | "
                           "systole-fluid --standalone FILE [--participant NAME]";

// The participant a standalone scene means: the one named, else its only systole-fluid entry.
std::string standaloneParticipant(const systole::yaml::Settings& scene, const std::string& given) {
  if (!given.empty()) return given;
  std::vector<std::string> fluids;
  const auto participants = scene.child("participants");
  for (const auto& name : participants.keys())
    if (participants.child(name).string("solver", "") == "systole-fluid") fluids.push_back(name);
  if (fluids.size() != 1)
    throw systole::ConfigError(scene.file() + ": --standalone needs --participant NAME when the "
                               "scene has " + std::to_string(fluids.size()) +
                               " systole-fluid participants");
  return fluids.front();
}

CommandLine parse(int argc, char** argv) {
  CommandLine result;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      result.check = true;
    } else if ((arg == "--scene" || arg == "--standalone") && i + 1 < argc) {
      result.standalone = arg == "--standalone";
      result.scene = argv[++i];
    } else if (arg == "--participant" && i + 1 < argc) {
      result.participant = argv[++i];
    } else {
      throw systole::ConfigError("unknown or incomplete argument '" + arg + "'; " + kUsage);
    }
  }
  if (result.scene.empty() || (result.participant.empty() && !result.standalone))
    throw systole::ConfigError(kUsage);
  return result;
}

// The fluid step: the window's remainder, or the `time-step` setting when that is smaller. A
// remainder only a rounding error above the setting is taken whole, so no sliver step follows.
double stepSize(double remaining, double setting) {
  return remaining <= setting * (1.0 + 1e-9) ? remaining : setting;
}

// This process's place among the participant's ranks (participants.NAME.ranks), as mpirun sets
// it; 0 of 1 when started alone.
int envInt(const char* key, int fallback) {
  const char* value = std::getenv(key);
  return value && *value ? std::atoi(value) : fallback;
}

void run(const CommandLine& args, const std::string& meshName,
         const systole::fluid::Tube1dSettings& settings) {
  // On N ranks (participants.NAME.ranks: N, started under mpirun) each rank registers, writes
  // and reads a contiguous share of the tube's vertices, in order, so the coupler's whole mesh is
  // the 1-rank mesh. The 1D Newton solve couples every cell to its neighbours and takes well
  // under a millisecond for the benchmark's 100 cells, so it is not split: every rank gathers the
  // whole area (MPI_Allgatherv) and solves the whole tube redundantly, with the same inputs in
  // the same order, hence bitwise the 1-rank results.
  const int size = envInt("OMPI_COMM_WORLD_SIZE", 1);
  int rank = 0;
  if (size > 1) {
    systole::transport::MpiEngine::instance(); // MPI_Init_thread(MULTIPLE); finalised by the adapter
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  }
  systole::fluid::Tube1d fluid(settings);
  const int total = fluid.vertexCount();
  const std::vector<double> x = fluid.vertexPositions();
  std::vector<int> counts(size), firsts(size);
  for (int r = 0; r < size; ++r) {
    firsts[r] = static_cast<int>(static_cast<long>(r) * total / size);
    counts[r] = static_cast<int>(static_cast<long>(r + 1) * total / size) - firsts[r];
  }
  const int first = firsts[rank], n = counts[rank];

  std::vector<double> coordinates;
  coordinates.reserve(3 * n);
  for (int i = first; i < first + n; ++i) coordinates.insert(coordinates.end(), {x[i], 0.0, 0.0});

  systole::Participant participant(args.participant, args.scene, rank, size);
  std::vector<systole::VertexID> ids(n);
  participant.setMeshVertices(meshName, coordinates, ids);

  std::vector<double> area(total, settings.wall.area);
  std::vector<double> pressure(n, settings.wall.pressure);
  if (participant.requiresInitialData()) {
    participant.writeData(meshName, "Pressure", ids, pressure);
  }
  participant.initialize();

  // Fluid steps may be shorter than the window (`time-step`). The coupler sends the area at the
  // window end only, and holding that value for every substep would make all but the first a
  // rigid-tube step, whose pressure answers a wider tube with a *higher* pressure: a positive
  // coupling eigenvalue that no under-relaxation can damp (tried: diverges for any ω). So the area
  // is interpolated linearly in time from the window start, as the wall actually moves.
  systole::fluid::FlowState checkpoint = fluid.state();
  systole::fluid::FlowState windowStart = fluid.state();
  std::vector<double> areaAtWindowEnd(total), ownArea(n);
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) checkpoint = fluid.state();
    const double remaining = participant.getMaxTimeStepSize();
    const double dt = stepSize(remaining, settings.timeStep);
    participant.readData(meshName, "CrossSectionLength", ids, remaining, ownArea);
    if (size > 1)
      MPI_Allgatherv(ownArea.data(), n, MPI_DOUBLE, areaAtWindowEnd.data(), counts.data(),
                     firsts.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    else
      areaAtWindowEnd = ownArea;
    if (dt == remaining) {
      area = areaAtWindowEnd; // the window's last step: exactly the coupled value
    } else {
      const double elapsed = fluid.state().time - windowStart.time;
      const double fraction = (elapsed + dt) / (elapsed + remaining);
      for (int i = 0; i < total; ++i) {
        area[i] = windowStart.area[i] + fraction * (areaAtWindowEnd[i] - windowStart.area[i]);
      }
    }
    const int iterations = fluid.step(dt, area);
    const auto& p = fluid.state().pressure;
    std::copy(p.data() + first, p.data() + first + n, pressure.begin());
    participant.writeData(meshName, "Pressure", ids, pressure);
    participant.advance(dt);
    const bool repeat = participant.requiresReadingCheckpoint();
    systole::log::debug("t ", fluid.state().time, " dt ", dt, ": ", iterations,
                        " Newton iterations, inlet pressure ", p[0], ", outlet pressure ",
                        p[total - 1], repeat ? " (window repeated)" : "");
    if (repeat) {
      fluid.setState(checkpoint);
    } else if (participant.isTimeWindowComplete()) {
      windowStart = fluid.state();
    }
  }
  participant.finalize();
}

} // namespace

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    CommandLine args = parse(argc, argv);
    const auto scene = systole::yaml::Settings::loadFile(args.scene);
    if (args.standalone) args.participant = standaloneParticipant(scene, args.participant);
    systole::log::setTag(args.participant + ":0");
    // The mesh name is all this needs beyond the settings; fromScene throws every problem found.
    const auto entry = systole::findSceneParticipant(scene, args.participant);
    if (entry.model == "navier-stokes" || entry.model == "stokes") {
      if (args.standalone) systole::fluid::runNavierStokesStandalone(args.scene, entry, scene);
      else systole::fluid::runNavierStokesCoupled(args.scene, args.participant, entry, scene,
                                                  args.check);
      return 0;
    }
    if (args.standalone)
      throw systole::ConfigError("--standalone runs the navier-stokes and stokes models; '" +
                                 args.participant + "' has model '" + entry.model + "'");
    const auto settings = systole::fluid::Tube1dSettings::fromScene(scene, args.participant);
    if (args.check) return 0;
    run(args, entry.mesh, settings);
    return 0;
  });
}
