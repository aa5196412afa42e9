// systole-rigid: rigid bodies (model rigid-6dof) as a coupled participant or on their own.
//
//   systole-rigid --scene FILE --participant NAME [--check]        coupled (through the coupler)
//   systole-rigid --standalone FILE --participant NAME [--check]   prescribed loads, no coupler
//
// Coupled: registers the bodies' surfaces as the participant's mesh, reads Pressure (or Traction)
// at its vertices, writes the rigid Displacement of every vertex; one rigid step per window.
// Standalone: reads only scene, time, output.dir and participants.NAME of the scene and steps
// with Δt = time.window. Both write trajectory-<body>.csv into the output directory
// ($SYSTOLE_OUTPUT_DIR, else output.dir, else out/<scene>). --check validates the settings and exits.
// Exit codes: 0 success, 1 run-time error (systole::Error), 2 configuration error.
#include "CoupledRun.hpp"
#include "common/Error.hpp"
#include "common/GuardedMain.hpp"
#include "common/Log.hpp"
#include "rigid-solver/model/Standalone.hpp"
#include "rigid-solver/model/Trajectory.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <sstream>
#include <string>

namespace {

const char* const kUsage =
    "usage: systole-rigid --scene FILE --participant NAME [--check]\n"
    "       systole-rigid --standalone FILE --participant NAME [--check]";

struct CommandLine {
  std::string scene, participant;
  bool standalone = false;
  bool check = false;
};

CommandLine parse(int argc, char** argv) {
  CommandLine result;
  bool sceneGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      result.check = true;
    } else if ((arg == "--scene" || arg == "--standalone") && i + 1 < argc) {
      if (sceneGiven) throw systole::ConfigError("give one of --scene or --standalone, once\n" + std::string(kUsage));
      sceneGiven = true;
      result.standalone = arg == "--standalone";
      result.scene = argv[++i];
    } else if (arg == "--participant" && i + 1 < argc) {
      result.participant = argv[++i];
    } else {
      throw systole::ConfigError("unknown or incomplete argument '" + arg + "'\n" + kUsage);
    }
  }
  if (result.scene.empty() || result.participant.empty()) throw systole::ConfigError(kUsage);
  return result;
}

int runStandalone(const CommandLine& args) {
  const auto run = systole::rigid::loadStandalone(args.scene, args.participant);
  if (args.check) return 0;
  const auto summary = systole::rigid::runStandalone(run);
  systole::log::info("standalone: ", summary.steps, " steps of ", run.timeStep, " s to t = ",
                     summary.endTime, " s");
  for (const auto& file : summary.files) systole::log::info("wrote ", file);
  return 0;
}

int runCoupled(const CommandLine& args) {
  const auto scene = systole::yaml::Settings::loadFile(args.scene);
  const auto entry = systole::findSceneParticipant(scene, args.participant);
  const auto settings = systole::rigid::RigidSettings::fromScene(scene, args.participant);
  if (const std::string problem = systole::rigid::missingSurfaceProblem(settings); !problem.empty())
    throw systole::ConfigError(scene.file() + ": participants." + args.participant +
                               ".settings.bodies: " + problem);
  if (args.check) return 0;
  systole::rigid::runCoupled(args.scene, args.participant, entry.mesh, settings,
                             systole::rigid::outputDirectory(scene));
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const CommandLine args = parse(argc, argv);
    systole::log::setTag(args.participant + (args.standalone ? ":standalone" : ":0"));
    return args.standalone ? runStandalone(args) : runCoupled(args);
  });
}
