#include "common/runtime/SolverMain.hpp"

#include "common/GuardedMain.hpp"
#include "common/Log.hpp"

#include <vector>

namespace systole::runtime {
namespace {

// The participant a standalone scene means: the one named, else its only entry run by `program`.
std::string standaloneParticipant(const yaml::Settings& scene, const SolverArguments& args,
                                  const std::string& program) {
  if (!args.participant.empty()) return args.participant;
  std::vector<std::string> mine;
  const yaml::Settings participants = scene.child("participants");
  for (const auto& name : participants.isMap() ? participants.keys() : std::vector<std::string>{})
    if (participants.child(name).string("solver", "") == program) mine.push_back(name);
  if (mine.size() != 1)
    throw ConfigError(scene.file() + ": --standalone needs --participant NAME when the scene has " +
                      std::to_string(mine.size()) + " " + program + " participants");
  return mine.front();
}

} // namespace

std::string SolverRun::outputDirectory(const std::string& own) const {
  if (!args.output.empty()) return args.output;
  return runDirectory.participantDirectory(own, args.participant);
}

void SolverRun::refuseMode(const std::string& why) const {
  throw ConfigError(args.scene + ": participant '" + args.participant + "' (model " + entry.model +
                    "): " + why);
}

int solverMain(int argc, char** argv, const std::string& program,
               const std::function<void(const SolverRun&)>& run) {
  return guardedMain([&] {
    SolverArguments args = parseSolverArguments(argc, argv, program);
    yaml::Settings scene = yaml::Settings::loadFile(args.scene);
    if (args.standalone) args.participant = standaloneParticipant(scene, args, program);
    log::setTag(args.participant + ":" + std::to_string(launchedRank().rank));
    SceneParticipant entry = findSceneParticipant(scene, args.participant);
    const SolverRun solver{program, args, scene, entry, RunDirectory::ofScene(scene)};
    run(solver);
    return 0;
  });
}

} // namespace systole::runtime
