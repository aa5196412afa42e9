#pragma once
// The command line of every Systole solver executable (systole-fluid, systole-solid,
// systole-rigid), one grammar for all:
//
//   PROGRAM --scene FILE --participant NAME [--check]        coupled, as the launcher starts it
//   PROGRAM --standalone FILE [--participant NAME] [--output DIR] [--check]
//                                                           no coupler: the model's own loads
//
// --check reads and checks everything the run would (settings, files, groups the settings name
// that can be checked without meshing) and exits 0, or 2 with one `file:line: key: message` per
// problem. In standalone mode the participant defaults to the scene's only one run by PROGRAM,
// and --output replaces the participant's output directory.
#include <string>

namespace systole::runtime {

struct SolverArguments {
  std::string scene, participant;
  std::string output;      ///< --output DIR (standalone only); "" when not given
  bool check = false;      ///< validate the scene and exit (systole check)
  bool standalone = false; ///< --standalone FILE instead of --scene FILE
};

/// Parses `argv`. Throws ConfigError with PROGRAM's usage for an unknown, repeated or incomplete
/// argument and when the scene or (coupled) the participant is missing. Without `allowStandalone`
/// only the coupled form is accepted (the small participants: dummies, test writers).
SolverArguments parseSolverArguments(int argc, char** argv, const std::string& program,
                                     bool allowStandalone = true);

/// This process's place among a participant's ranks (participants.NAME.ranks), as mpirun sets it
/// in the environment; 0 of 1 when started alone. Readable before MPI is initialised.
struct LaunchedRank {
  int rank = 0, size = 1;
  /// The contiguous block [first, first + count) of `total` items this rank owns, in rank order.
  struct Share {
    int first = 0, count = 0;
  };
  Share shareOf(int total) const {
    const int first = static_cast<int>(static_cast<long>(rank) * total / size);
    return {first, static_cast<int>(static_cast<long>(rank + 1) * total / size) - first};
  }
};
LaunchedRank launchedRank();

} // namespace systole::runtime
