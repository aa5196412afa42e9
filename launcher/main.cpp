// systole: the launcher. Everything but argument handling lives in systole_launcher_core.
#include "CommandLine.hpp"
#include "Launcher.hpp"

#include <iostream>
#include <unistd.h>

int main(int argc, char** argv) {
  using namespace systole::launcher;
  auto commandLine = parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  switch (commandLine.command) {
  case CommandLine::Command::Help:
    std::cout << usage();
    return exitOk;
  case CommandLine::Command::Invalid:
    std::cerr << "systole: " << commandLine.error << "\n\n" << usage();
    return exitConfigError;
  case CommandLine::Command::Check:
  case CommandLine::Command::Run:
  case CommandLine::Command::Quantities:
    break;
  }
  LauncherOptions options;
  options.quiet = commandLine.quiet;
  options.terminal = ::isatty(STDOUT_FILENO) == 1;
  Launcher launcher(options);
  try {
    switch (commandLine.command) {
    case CommandLine::Command::Check: return launcher.check(commandLine.scene);
    case CommandLine::Command::Quantities: return launcher.quantities(commandLine.scene, commandLine.output);
    default: return launcher.run(commandLine.scene);
    }
  } catch (const std::exception& e) {
    // Only resource failures (no pipes, no fork) get here; every child is reaped by then.
    std::cerr << "systole: " << e.what() << '\n';
    return exitFailure;
  }
}
