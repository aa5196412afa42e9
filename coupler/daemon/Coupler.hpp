#pragma once
// The daemon's run from start to end: listen, gather participants, build the data and mappings,
// run the scheme, write outputs, finish or abort everyone. Exit codes: 0 success, 1 run failure.
#include "coupler/config/Scene.hpp"

#include <chrono>
#include <string>

namespace systole::daemon {

class ParticipantHub;

class Coupler {
public:
  /// `token`: the run token participants must present (the launcher passes $SYSTOLE_TOKEN, or
  /// $SYSTOLE_TOKEN_FILE on another host; a coupler started by hand makes one up and writes it
  /// to the address file).
  Coupler(const config::Scene& scene, std::string token);
  int run();

private:
  /// After every participant initialized: data and mappings, the scheme's windows, the outputs,
  /// every participant's finalize(), the summary. Throws Error when the run fails.
  void couple(ParticipantHub& hub, const std::string& outDir,
              std::chrono::steady_clock::time_point start);

  const config::Scene& scene_;
  std::string token_;
};

/// Where a coupler writes "ADDRESS TOKEN" for participants started by hand:
/// <output.dir>/.systole/coupler (honours $SYSTOLE_OUTPUT_DIR over output.dir).
std::string addressFilePath(const config::Scene& scene);

} // namespace systole::daemon
