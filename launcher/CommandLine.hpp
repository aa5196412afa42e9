#pragma once
// The launcher's command line, parsed apart from main() so the rules are testable.
#include <string>
#include <vector>

namespace systole::launcher {

struct CommandLine {
  enum class Command { Help, Check, Run, Quantities, Invalid };
  Command command = Command::Invalid;
  std::string scene;
  bool quiet = false;
  std::string output; ///< quantities: --output DIR; empty: the scene's output directory
  std::string error; ///< Invalid only: what is wrong, one line
};

/// `args` without argv[0].
CommandLine parseCommandLine(const std::vector<std::string>& args);

/// The text printed by `systole --help`.
std::string usage();

} // namespace systole::launcher
