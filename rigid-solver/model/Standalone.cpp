#include "Standalone.hpp"

#include "Trajectory.hpp"
#include "common/runtime/RunDirectory.hpp"

#include <cmath>
#include <sstream>

namespace systole::rigid {
namespace {

// time: {window, end}, checked as the scene loader checks it for coupled runs.
void readTime(const yaml::Settings& time, StandaloneRun& run) {
  const double window = time.requiredNumber("window", yaml::Range::positive());
  const double end = time.requiredNumber("end", yaml::Range::positive());
  time.finish();
  if (window <= 0.0 || end <= 0.0) return;
  const double ratio = end / window;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 0.5) {
    std::ostringstream message;
    message << "must be a positive whole number of time windows (end / window = " << ratio << ")";
    time.child("end").error(message.str());
    return;
  }
  run.timeStep = window;
  run.steps = static_cast<long>(std::round(ratio));
}

} // namespace

StandaloneRun loadStandalone(const std::string& scenePath, const std::string& participant) {
  const yaml::Settings scene = yaml::Settings::loadFile(scenePath);
  StandaloneRun run;
  readTime(scene.required("time"), run);
  run.outputDirectory = runtime::RunDirectory::ofScene(scene).path();
  // fromScene throws the errors of the whole document, the time section's included.
  run.settings = RigidSettings::fromScene(scene, participant);
  return run;
}

StandaloneSummary runStandalone(const StandaloneRun& run) {
  RigidSystem system(run.settings.model);
  system.start(0.0, false);
  TrajectoryWriter writer(run.outputDirectory, system);
  writer.write(system);
  for (long n = 1; n <= run.steps; ++n) {
    system.step(run.timeStep);
    if (n % run.settings.outputEvery == 0 || n == run.steps) writer.write(system);
  }
  return {run.steps, system.time(), writer.paths()};
}

} // namespace systole::rigid
