#include "RemoteCommand.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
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

std::string shellQuoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || (c != '\0' && std::strchr("_@%+=:,./-", c));
  });
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

CommandLine placeOnHost(const RemoteCommand& remote, const std::string& executable,
                        const std::vector<std::string>& args, const Environment& environment) {
  std::vector<std::string> remoteWords{"env"};
  for (const auto& [key, value] : environment) remoteWords.push_back(key + "=" + value);
  remoteWords.push_back(executable);
  remoteWords.insert(remoteWords.end(), args.begin(), args.end());
  std::vector<std::string> line;
  for (std::string word : remote.words) {
    if (word == "{command}") {
      line.insert(line.end(), remoteWords.begin(), remoteWords.end());
      continue;
    }
    if (word == "{shell-command}") {
      std::string joined;
      for (const auto& w : remoteWords) joined += (joined.empty() ? "" : " ") + shellQuoted(w);
      line.push_back(joined);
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
