#include "Launcher.hpp"

#include "CouplingRun.hpp"
#include "QuantitiesReport.hpp"
#include "SolverCheck.hpp"
#include "common/Error.hpp"
#include "coupler/config/SceneLoader.hpp"

#include <cstdlib>
#include <filesystem>

namespace systole::launcher {
namespace {

ExecutableResolver resolverFor(const LauncherOptions& options) {
  const char* path = std::getenv("PATH");
  return ExecutableResolver(options.ownDirectory.value_or(ExecutableResolver::ownExecutableDirectory()),
                            options.searchPath.value_or(path ? path : ""));
}

/// Solvers may run from another directory, so {scene} is always absolute.
std::string absolutePath(const std::string& path) {
  std::error_code ec;
  auto result = std::filesystem::absolute(path, ec);
  return ec ? path : result.lexically_normal().string();
}

std::vector<std::string> participantNames(const config::Scene& scene) {
  if (!scene.participantOrder.empty()) return scene.participantOrder;
  std::vector<std::string> names;
  for (const auto& [name, participant] : scene.participants) names.push_back(name);
  return names;
}

/// Every participant's command line (for its `--check`, or for the run); all problems reported
/// at once, then nullopt.
std::optional<std::vector<ParticipantCommand>> participantCommands(const config::Scene& scene,
                                                                   const ExecutableResolver& resolver,
                                                                   std::ostream& err, bool forCheck) {
  std::vector<ParticipantCommand> commands;
  bool ok = true;
  for (const auto& name : participantNames(scene)) {
    const auto* participant = scene.findParticipant(name);
    if (!participant) continue; // SceneLoader guarantees the order names exist
    try {
      commands.push_back(makeParticipantCommand(*participant, absolutePath(scene.file), resolver));
      wrapForRanks(commands.back(), *participant, scene, absolutePath(config::outputDirectory(scene.output)),
                   resolver, forCheck);
      if (!participant->host.empty()) {
        const std::string& remote = participant->remoteCommand.empty() ? scene.coupler.remoteCommand
                                                                        : participant->remoteCommand;
        commands.back().remote = makeRemoteCommand(participant->host, remote,
                                                   "participant '" + name + "' (host: " + participant->host + ")",
                                                   resolver);
      }
    } catch (const ConfigError& e) {
      err << e.what() << '\n';
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return commands;
}

} // namespace

Launcher::Launcher(LauncherOptions options) : options_(std::move(options)) {}

std::optional<config::Scene> Launcher::load(const std::string& scenePath) {
  try {
    return config::loadScene(scenePath);
  } catch (const ConfigError& e) {
    *options_.err << e.what() << '\n' << std::flush;
    return std::nullopt;
  }
}

int Launcher::check(const std::string& scenePath) {
  auto scene = load(scenePath);
  return scene ? check(*scene) : exitConfigError;
}

int Launcher::check(const config::Scene& scene) {
  auto commands = participantCommands(scene, resolverFor(options_), *options_.err, true);
  if (!commands) return exitConfigError;
  if (int code = SolverCheck::run(*commands, *options_.err, options_.checkTimeout); code != 0) return code;
  *options_.out << "scene OK: " << commands->size() << " participants, " << scene.time.windows << " windows\n"
                << std::flush;
  return exitOk;
}

int Launcher::run(const std::string& scenePath) {
  auto scene = load(scenePath);
  return scene ? run(*scene) : exitConfigError;
}

int Launcher::run(const config::Scene& scene) {
  if (int code = check(scene); code != exitOk) return code;
  auto resolver = resolverFor(options_);
  ParticipantCommand coupler{"coupler", "", {absolutePath(scene.file)}, std::nullopt};
  try {
    coupler.executable = resolver.resolve(options_.couplerExecutable, "the coupler", "executable");
    if (!scene.coupler.host.empty())
      coupler.remote = makeRemoteCommand(scene.coupler.host, scene.coupler.remoteCommand,
                                         "the coupler (host: " + scene.coupler.host + ")", resolver);
  } catch (const ConfigError& e) {
    *options_.err << e.what() << '\n' << std::flush;
    return exitFailure;
  }
  auto commands = participantCommands(scene, resolver, *options_.err, false);
  if (!commands) return exitConfigError; // a solver vanished since the check
  CouplingRun run(scene, std::move(coupler), std::move(*commands), options_);
  return run.execute();
}

int Launcher::quantities(const std::string& scenePath, const std::string& outputDir) {
  auto scene = load(scenePath);
  if (!scene) return exitConfigError;
  if (scene->output.quantities.empty()) {
    *options_.err << scene->file << ": output.quantities: the scene defines no quantities; add e.g. "
                  << "{name: tip, file: watch-tip.csv, column: Displacement_y, reduce: max}\n" << std::flush;
    return exitConfigError;
  }
  const std::string dir = outputDir.empty() ? config::outputDirectory(scene->output) : outputDir;
  if (!std::filesystem::is_directory(dir))
    *options_.err << "systole: no output directory " << dir << " (run the scene first, or pass --output DIR)\n";
  return reportQuantities(*scene, dir, *options_.out, *options_.err) ? exitOk : exitQuantityFailed;
}

} // namespace systole::launcher
