#pragma once
// `systole check` and `systole run`: validate a scene, then start the coupler and every participant,
// show progress, stop everything on the first failure, and sum up. The scene may be given as a path
// or as a struct, and the coupler executable is an option, so tests drive the whole orchestration
// with shell scripts standing in for the real processes.
#include "coupler/config/Scene.hpp"

#include <iostream>
#include <optional>
#include <ostream>
#include <string>

namespace systole::launcher {

/// Process exit codes of the launcher (a stop by signal S gives 128 + S: 130, 143).
/// exitQuantityFailed: `systole quantities` only.
enum ExitCode : int { exitOk = 0, exitFailure = 1, exitConfigError = 2, exitQuantityFailed = 3 };

struct LauncherOptions {
  /// Name or path of the coupler, resolved like a `solver:` value.
  std::string couplerExecutable = "systole-coupler";
  /// Where bare executable names are looked up first; nullopt: the launcher's own directory.
  std::optional<std::string> ownDirectory;
  /// PATH-style search list; nullopt: this process's PATH.
  std::optional<std::string> searchPath;
  bool quiet = false;    ///< children's output: only error lines
  bool terminal = false; ///< `out` is a terminal: progress is redrawn in place
  std::ostream* out = &std::cout; ///< progress, "scene OK", summary (borrowed)
  std::ostream* err = &std::cerr; ///< errors, children's stderr, launcher notes (borrowed)

  double checkTimeout = 60.0;     ///< [s] for each solver's --check run
  double killGrace = 3.0;         ///< [s] between SIGTERM and SIGKILL when stopping
  double participantGrace = 10.0; ///< [s] a participant may outlive a coupler that exited 0
  double couplerGrace = 30.0;     ///< [s] the coupler may outlive participants that all exited 0
  double progressInterval = 2.0;  ///< [s] between progress lines when `out` is not a terminal
};

class Launcher {
public:
  explicit Launcher(LauncherOptions options = {});

  /// Loads and validates the scene, then runs every solver with `--check`. Prints
  /// "scene OK: N participants, M windows" on success. Returns exitOk, exitConfigError (scene
  /// invalid, solver missing, a solver's check exited 2) or exitFailure (a check crashed).
  int check(const std::string& scenePath);
  /// Same for a scene built in memory; `scene.file` is what {scene} stands for.
  int check(const config::Scene& scene);

  /// check(), then the coupled run. Returns exitOk only when every process exited 0; the check's
  /// code when it failed; exitFailure when a process failed or the run was stuck; 128 + signal when
  /// SIGINT/SIGTERM stopped it. Every child has been reaped when it returns. A run that finished
  /// then computes the scene's output.quantities (as quantities() does; they do not change the
  /// exit code).
  int run(const std::string& scenePath);
  int run(const config::Scene& scene);

  /// `systole quantities`: the scene's output.quantities computed on `outputDir` (empty: the
  /// scene's output directory), written to quantities.csv there and printed. Returns exitOk when
  /// none failed, exitQuantityFailed when one did (outside its tolerance, or not computable),
  /// exitConfigError for an invalid scene or one without quantities.
  int quantities(const std::string& scenePath, const std::string& outputDir);

private:
  std::optional<config::Scene> load(const std::string& scenePath);

  LauncherOptions options_;
};

} // namespace systole::launcher
