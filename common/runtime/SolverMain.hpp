#pragma once
// The frame every solver executable's main() shares: the exit-code contract (GuardedMain.hpp),
// the command line (SolverArguments.hpp), the scene, this participant's entry, the log tag and
// the run directory. A solver supplies only what runs its models:
//
//   int main(int argc, char** argv) {
//     return systole::runtime::solverMain(argc, argv, "systole-solid", [](const SolverRun& run) {
//       ... read the settings (throwing every problem), return if run.args.check, run ...
//     });
//   }
#include "common/runtime/RunDirectory.hpp"
#include "common/runtime/SolverArguments.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <functional>
#include <string>

namespace systole::runtime {

/// What one solver process runs: borrowed by the model's code for the length of the run.
struct SolverRun {
  std::string program; ///< e.g. "systole-fluid", for messages
  SolverArguments args;
  yaml::Settings scene;
  SceneParticipant entry;
  RunDirectory runDirectory;

  /// Where this participant writes when its settings say output.dir `own`: --output when given,
  /// else `own` moved under $SYSTOLE_OUTPUT_DIR when that is set (RunDirectory).
  std::string outputDirectory(const std::string& own) const;
  /// Throws ConfigError "<scene>: participant 'NAME' (model M): <why>", for a mode (standalone,
  /// coupled, ranks) the model does not run in.
  [[noreturn]] void refuseMode(const std::string& why) const;
};

/// Parses the command line, loads the scene, finds the participant (in standalone mode the one
/// named, else the scene's only participant with `solver: <program>`), tags the log
/// "<participant>:<rank>" and calls `run`. Returns the exit code: 0, 1 run-time error, 2
/// configuration error (the scene's problems, one line each).
int solverMain(int argc, char** argv, const std::string& program,
               const std::function<void(const SolverRun&)>& run);

} // namespace systole::runtime
