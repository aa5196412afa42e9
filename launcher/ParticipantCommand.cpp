#include "ParticipantCommand.hpp"

#include <cstdlib>

namespace systole::launcher {
namespace {
void replaceAll(std::string& text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
}
} // namespace

std::string substitute(std::string text, const std::string& scenePath, const std::string& participant) {
  replaceAll(text, "{scene}", scenePath);
  replaceAll(text, "{participant}", participant);
  return text;
}

ParticipantCommand makeParticipantCommand(const config::ParticipantSettings& participant, const std::string& scenePath,
                                          const ExecutableResolver& resolver) {
  ParticipantCommand command;
  command.name = participant.name;
  command.executable = resolver.resolve(participant.solver, "participant '" + participant.name + "'");
  for (const auto& arg : participant.args) command.args.push_back(substitute(arg, scenePath, participant.name));
  return command;
}

void wrapForRanks(ParticipantCommand& command, const config::ParticipantSettings& participant,
                  const config::Scene& scene, const std::string& runDirectory,
                  const ExecutableResolver& resolver, bool forCheck) {
  if (participant.ranks <= 1) return;
  std::vector<std::string> args = {"-np", std::to_string(participant.ranks), "--oversubscribe"};
  if (scene.coupler.listen == "mpi-port" && !forCheck) {
    const char* own = std::getenv("OMPI_MCA_pmix_server_uri");
    args.push_back("--ompi-server");
    args.push_back(own && *own ? own : "file:" + runDirectory + "/.systole/ompi-server.uri");
  }
  args.push_back(command.executable);
  args.insert(args.end(), command.args.begin(), command.args.end());
  command.executable = resolver.resolve("mpirun", "participant '" + participant.name + "' (ranks: " +
                                                      std::to_string(participant.ranks) + ")", "ranks");
  command.args = std::move(args);
}

} // namespace systole::launcher
