#pragma once
// Starting a process on another host: the scene's `remote-command:` template (ssh-style, e.g.
// "ssh {host} {shell-command}" or "ip netns exec {host} {command}") filled in for one process. The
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

/// `word` as a POSIX shell reads it back: as is when it holds only characters no shell treats
/// specially, else in single quotes (a ' inside becomes '\'').
std::string shellQuoted(const std::string& word);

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
/// {host} replaced in every word, the word {command} replaced by the words
/// `env K1=V1 ... executable args...`, the word {shell-command} by the same as one word, quoted for
/// a POSIX shell (ssh joins its arguments and hands them to the remote user's shell, so a path
/// with a space would otherwise split).
CommandLine placeOnHost(const RemoteCommand& remote, const std::string& executable,
                        const std::vector<std::string>& args, const Environment& environment);

} // namespace systole::launcher
