#pragma once
// A solid-fe problem assembled from its scene settings: the mesh (read or meshed), the model with
// its constraints and loads, the time integrator, and the output (XDMF fields, watch-point CSV).
// Used by both the standalone and the coupled mode of systole-solid.
#include "common/fem/WatchPoints.hpp"
#include "common/fem/XdmfWriter.hpp"
#include "solid-solver/fe/SolidFeSettings.hpp"

#include <memory>

namespace systole::solid {

class SolidFeCase {
public:
  /// Throws ConfigError (mesh file, group names, value sizes) or DataError (bad cells).
  explicit SolidFeCase(const SolidFeSettings& settings);

  SolidModel& model() { return *model_; }
  TimeIntegrator& integrator() { return *integrator_; }
  const SolidFeSettings& settings() const { return settings_; }

  /// Writes fields (if due at this output index) and watch points for the current state.
  void writeOutput(int index);

private:
  SolidFeSettings settings_;
  std::unique_ptr<SolidModel> model_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::unique_ptr<fem::XdmfWriter> fields_;
  std::unique_ptr<fem::WatchPointWriter> watch_;
};

/// Standalone run: static (load steps) or dynamic to time.end with step time.window.
/// Returns the number of steps taken.
int runStandalone(SolidFeCase& problem);

} // namespace systole::solid
