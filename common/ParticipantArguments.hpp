#pragma once
// The command line every small participant (dummies, test writers) accepts, as the launcher
// starts it: `--scene FILE --participant NAME [--check]` (the coupled form of the solvers' command
// line, common/runtime/SolverArguments.hpp).
#include <string>

namespace systole {

struct ParticipantArguments {
  std::string scene, participant;
  bool check = false; ///< validate the scene and exit (systole check)
};

/// Throws ConfigError naming `program`'s usage for an unknown or incomplete argument, or when
/// --scene or --participant is missing. Call it inside guardedMain (exit code 2).
ParticipantArguments parseParticipantArguments(int argc, char** argv, const std::string& program);

} // namespace systole
