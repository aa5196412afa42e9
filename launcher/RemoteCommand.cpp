#include "RemoteCommand.hpp"

#include <sstream>

namespace systole::launcher {

RemoteCommand makeRemoteCommand(const std::string& host, const std::string& templateText, const std::string& what,
                                const ExecutableResolver& resolver) {
  RemoteCommand remote{host, {}};
  std::istringstream words(templateText);
  for (std::string word; words >> word;) remote.words.push_back(word);
  if (!remote.words.empty()) remote.words.front() = resolver.resolve(remote.words.front(), what, "remote-command");
  return remote;
}

CommandLine placeOnHost(const RemoteCommand& remote, const std::string& executable,
                        const std::vector<std::string>& args, const Environment& environment) {
  std::vector<std::string> line;
  for (std::string word : remote.words) {
    if (word == "{command}") {
      line.push_back("env");
      for (const auto& [key, value] : environment) line.push_back(key + "=" + value);
      line.push_back(executable);
      line.insert(line.end(), args.begin(), args.end());
      continue;
    }
    for (std::size_t at = word.find("{host}"); at != std::string::npos; at = word.find("{host}", at + remote.host.size()))
      word.replace(at, 6, remote.host);
    line.push_back(word);
  }
  CommandLine command;
  if (line.empty()) return command;
  command.executable = line.front();
  command.args.assign(line.begin() + 1, line.end());
  return command;
}

} // namespace systole::launcher
