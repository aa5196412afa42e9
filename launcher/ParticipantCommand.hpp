#pragma once
// The command line that starts one participant, built from its scene entry.
#include "ExecutableResolver.hpp"
#include "RemoteCommand.hpp"
#include "coupler/config/Scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace systole::launcher {

struct ParticipantCommand {
  std::string name;       ///< participant name
  std::string executable; ///< resolved absolute path
  std::vector<std::string> args;
  /// Set when the scene places it on a host (`host:`): started through the remote command.
  std::optional<RemoteCommand> remote;
};

/// Resolves `solver:` and substitutes {scene} (with `scenePath`, which should be absolute, since
/// the solver may resolve it from another directory) and {participant} in every argument.
/// Throws ConfigError naming the participant when the solver cannot be found.
ParticipantCommand makeParticipantCommand(const config::ParticipantSettings& participant, const std::string& scenePath,
                                          const ExecutableResolver& resolver);

/// A participant with `ranks: N > 1` runs as its own MPI job: `mpirun -np N --oversubscribe
/// [--ompi-server file:URI] SOLVER ARGS...`. Over mpi-port the job must share the coupler's
/// ompi-server (in `runDirectory`, or $OMPI_MCA_pmix_server_uri when the user runs one).
/// Unchanged for 1 rank. Throws ConfigError when mpirun cannot be found. `forCheck` leaves the
/// ompi-server out: a `--check` connects to nothing, and it runs before the coupler has written
/// the server's URI (mpirun then complains about the missing file, and now and then crashes).
void wrapForRanks(ParticipantCommand& command, const config::ParticipantSettings& participant,
                  const config::Scene& scene, const std::string& runDirectory,
                  const ExecutableResolver& resolver, bool forCheck = false);

/// Replaces every occurrence of each {key} in `text`.
std::string substitute(std::string text, const std::string& scenePath, const std::string& participant);

} // namespace systole::launcher
