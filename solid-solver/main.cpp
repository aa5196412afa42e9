// systole-solid: the tube wall of the 1D elastic-tube benchmark as a coupled participant.
//
//   systole-solid --scene FILE --participant NAME [--check]
//
// Reads Pressure on its mesh, writes CrossSectionLength (the cross-section area a(p) of the tube
// law, despite the preCICE-inherited name). --check validates this participant's part of the scene
// and exits. Exit codes: 0 success, 1 run-time error (systole::Error), 2 configuration error.
//
// The wall's vertices are (x_i, r0, 0) listed outlet first: the fluid lists the same x in the
// opposite order on the axis, so the two meshes never match index by index and the coupler's
// nearest-neighbor mapping has real work to do.
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "solid-solver/model/TubeWall1d.hpp"
#include "systole/Participant.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace {

struct CommandLine {
  std::string scene, participant;
  bool check = false;
};

CommandLine parse(int argc, char** argv) {
  CommandLine result;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      result.check = true;
    } else if ((arg == "--scene" || arg == "--participant") && i + 1 < argc) {
      (arg == "--scene" ? result.scene : result.participant) = argv[++i];
    } else {
      throw systole::ConfigError(
          "unknown or incomplete argument '" + arg +
          "'; usage: systole-solid --scene FILE --participant NAME [--check]");
    }
  }
  if (result.scene.empty() || result.participant.empty())
    throw systole::ConfigError("usage: systole-solid --scene FILE --participant NAME [--check]");
  return result;
}

void run(const CommandLine& args, const std::string& meshName,
         const systole::solid::TubeWall1dSettings& settings) {
  const systole::solid::TubeWall1d wall(settings);
  const int n = wall.vertexCount();
  const std::vector<double> x = wall.vertexPositions();

  std::vector<double> coordinates;
  coordinates.reserve(3 * n);
  for (int j = 0; j < n; ++j) {
    coordinates.insert(coordinates.end(), {x[n - 1 - j], wall.law().radius(), 0.0});
  }

  systole::Participant participant(args.participant, args.scene);
  std::vector<systole::VertexID> ids(n);
  participant.setMeshVertices(meshName, coordinates, ids);

  std::vector<double> pressure(n, settings.wall.pressure);
  std::vector<double> area(n, settings.wall.area);
  if (participant.requiresInitialData()) {
    participant.writeData(meshName, "CrossSectionLength", ids, area);
  }
  participant.initialize();

  long steps = 0;
  while (participant.isCouplingOngoing()) {
    // The wall has no state: a checkpoint is empty, but the request must still be consumed.
    (void)participant.requiresWritingCheckpoint();
    const double dt = participant.getMaxTimeStepSize();
    participant.readData(meshName, "Pressure", ids, dt, pressure);
    wall.solve(pressure, area);
    participant.writeData(meshName, "CrossSectionLength", ids, area);
    participant.advance(dt);
    const bool repeat = participant.requiresReadingCheckpoint();
    ++steps;
    systole::log::debug("step ", steps, " dt ", dt, repeat ? " (window repeated)" : "",
                        " area at inlet ", area[n - 1], " at outlet ", area[0]);
  }
  participant.finalize();
}

// A ConfigError may carry several problems, one per line: log each as its own line.
void logLines(const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) systole::log::error(line);
}

} // namespace

int main(int argc, char** argv) {
  try {
    const CommandLine args = parse(argc, argv);
    systole::log::setTag(args.participant + ":0");
    const auto scene = systole::yaml::Settings::loadFile(args.scene);
    // The mesh name is all this needs beyond the settings; fromScene throws every problem found.
    const auto entry = systole::findSceneParticipant(scene, args.participant);
    const auto settings = systole::solid::TubeWall1dSettings::fromScene(scene, args.participant);
    if (args.check) return 0;
    run(args, entry.mesh, settings);
    return 0;
  } catch (const systole::ConfigError& e) {
    logLines(e.what());
    return 2;
  } catch (const systole::Error& e) {
    logLines(e.what());
    return 1;
  } catch (const std::exception& e) { // a bug, not a user error: still leave with a message
    systole::log::error("internal error: ", e.what());
    return 1;
  }
}
