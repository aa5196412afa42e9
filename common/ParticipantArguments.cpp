#include "common/ParticipantArguments.hpp"

#include "common/Error.hpp"

namespace systole {

ParticipantArguments parseParticipantArguments(int argc, char** argv, const std::string& program) {
  const std::string usage = "usage: " + program + " --scene FILE --participant NAME [--check]";
  ParticipantArguments result;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") result.check = true;
    else if (arg == "--scene" && i + 1 < argc) result.scene = argv[++i];
    else if (arg == "--participant" && i + 1 < argc) result.participant = argv[++i];
    else throw ConfigError("unknown or incomplete argument '" + arg + "'; " + usage);
  }
  if (result.scene.empty() || result.participant.empty()) throw ConfigError(usage);
  return result;
}

} // namespace systole
