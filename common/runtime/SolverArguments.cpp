#include "common/runtime/SolverArguments.hpp"

#include "common/Error.hpp"

#include <cstdlib>

namespace systole::runtime {
namespace {

std::string usageOf(const std::string& program, bool allowStandalone) {
  std::string usage = "usage: " + program + " --scene FILE --participant NAME [--check]";
  if (allowStandalone)
    usage += " | " + program + " --standalone FILE [--participant NAME] [--output DIR] [--check]";
  return usage;
}

int environmentInteger(const char* key, int fallback) {
  const char* value = std::getenv(key);
  return value && *value ? std::atoi(value) : fallback;
}

} // namespace

SolverArguments parseSolverArguments(int argc, char** argv, const std::string& program,
                                     bool allowStandalone) {
  const std::string usage = usageOf(program, allowStandalone);
  SolverArguments result;
  auto refuse = [&](const std::string& arg, const char* what) {
    throw ConfigError(what + ("'" + arg + "'; ") + usage);
  };
  bool sceneGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool valued = arg == "--scene" || arg == "--participant" ||
                        (allowStandalone && (arg == "--standalone" || arg == "--output"));
    if (arg == "--check") {
      result.check = true;
    } else if (!valued || i + 1 == argc) {
      refuse(arg, "unknown or incomplete argument ");
    } else if (arg == "--participant") {
      result.participant = argv[++i];
    } else if (arg == "--output") {
      result.output = argv[++i];
    } else if (sceneGiven) {
      refuse(arg, "give one of --scene or --standalone, once: got a second ");
    } else {
      sceneGiven = true;
      result.standalone = arg == "--standalone";
      result.scene = argv[++i];
    }
  }
  if (result.scene.empty() || (result.participant.empty() && !result.standalone))
    throw ConfigError(usage);
  if (!result.output.empty() && !result.standalone)
    throw ConfigError("--output is for --standalone runs (a coupled run writes where the scene "
                      "says, or under $SYSTOLE_OUTPUT_DIR); " + usage);
  return result;
}

LaunchedRank launchedRank() {
  return {environmentInteger("OMPI_COMM_WORLD_RANK", 0), environmentInteger("OMPI_COMM_WORLD_SIZE", 1)};
}

} // namespace systole::runtime
