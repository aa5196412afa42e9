#pragma once
// Starting a process on another host: the scene's `remote-command:` template (ssh-style, e.g.
// "ssh {host} {command}" or "ip netns exec {host} {command}") filled in for one process. The
// environment the process needs (coupler address, run directory, where the run token is) travels
// on the command line as `env K=V ...`, since ssh does not forward the launcher's environment;
// the token itself never does (CouplingRun passes SYSTOLE_TOKEN_FILE, see TokenFile).
#include "ChildProcess.hpp"
#include "ExecutableResolver.hpp"

#include <string>
#include <vector>

namespace systole::launcher {

struct RemoteCommand {
  std::string host;
  /// The template split into words; the first one resolved to a path (like a solver).
  std::vector<std::string> words;
};

/// Splits `templateText` at whitespace (no shell quoting) and resolves its first word. Throws
/// ConfigError naming `what` when that program cannot be found. (SceneLoader has checked that
/// {host} and the word {command} are there.)
RemoteCommand makeRemoteCommand(const std::string& host, const std::string& templateText, const std::string& what,
                                const ExecutableResolver& resolver);

struct CommandLine {
  std::string executable;
  std::vector<std::string> args;
};

/// The command line that runs `executable args...` on `remote.host` with `environment` set:
/// {host} replaced in every word, the word {command} replaced by
/// `env K1=V1 ... executable args...`.
CommandLine placeOnHost(const RemoteCommand& remote, const std::string& executable,
                        const std::vector<std::string>& args, const Environment& environment);

} // namespace systole::launcher
