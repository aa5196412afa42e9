#include "CommandLine.hpp"

namespace systole::launcher {

CommandLine parseCommandLine(const std::vector<std::string>& args) {
  CommandLine result;
  auto invalid = [&](std::string error) {
    result.command = CommandLine::Command::Invalid;
    result.error = std::move(error);
    return result;
  };
  if (args.empty()) return invalid("no command given");
  const std::string& command = args[0];
  if (command == "help" || command == "--help" || command == "-h") {
    result.command = CommandLine::Command::Help;
    return result;
  }
  using Command = CommandLine::Command;
  if (command == "check") result.command = Command::Check;
  else if (command == "run") result.command = Command::Run;
  else if (command == "quantities") result.command = Command::Quantities;
  else return invalid("unknown command '" + command + "'");
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      result.command = Command::Help;
      return result;
    }
    if (arg == "--quiet" && result.command == Command::Run) {
      result.quiet = true;
    } else if (arg == "--output" && result.command == Command::Quantities) {
      if (i + 1 >= args.size() || args[i + 1].empty()) return invalid("--output needs a directory");
      result.output = args[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      return invalid("unknown option '" + arg + "' for '" + command + "'");
    } else if (result.scene.empty()) {
      result.scene = arg;
    } else {
      return invalid("'" + command + "' takes one scene file, got '" + result.scene + "' and '" + arg + "'");
    }
  }
  if (result.scene.empty()) return invalid("'" + command + "' needs a scene file");
  return result;
}

std::string usage() {
  return "usage: systole <command> [options]\n"
         "\n"
         "commands:\n"
         "  check SCENE          validate the scene and every solver's settings (solver --check)\n"
         "  run SCENE [--quiet]  check, then start the coupler and all participants and show progress;\n"
         "                       --quiet shows only error lines of the processes' output\n"
         "  quantities SCENE [--output DIR]\n"
         "                       compute the scene's output.quantities from a finished run's output\n"
         "                       directory (DIR, else $SYSTOLE_OUTPUT_DIR, else output.dir), write\n"
         "                       quantities.csv there and print them (`run` does this after a run that\n"
         "                       finished; its exit code does not depend on them)\n"
         "  help, --help         this text\n"
         "\n"
         "Solvers named by `solver:` are looked up next to this executable, then on PATH;\n"
         "a value containing '/' is a path.\n"
         "exit codes: 0 success, 1 a process failed, 2 invalid scene or settings,\n"
         "            3 (quantities) a quantity failed its tolerance or could not be computed,\n"
         "            130/143 stopped by SIGINT/SIGTERM\n";
}

} // namespace systole::launcher
