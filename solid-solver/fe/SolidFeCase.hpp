#pragma once
// A solid-fe problem assembled from its scene settings: the mesh (read or meshed), the model with
// its constraints and loads, the time integrator, and the output (XDMF fields, watch-point CSV).
// Used by both the standalone and the coupled mode of systole-solid.
#include "common/fem/WatchPoints.hpp"
#include "common/fem/XdmfWriter.hpp"
#include "solid-solver/fe/SolidFeSettings.hpp"

#include <fstream>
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
  /// From now on writeOutput also writes the total force of surface load `index` (the coupled
  /// load as the solid applied it in its last solve) to <output dir>/interface-load.csv, columns
  /// time,fx,fy,fz [N; N/m in 2D] with 17 significant digits: the other half of a force balance
  /// against what the fluid wrote. Error when the file cannot be created.
  void recordInterfaceLoad(int index);

private:
  SolidFeSettings settings_;
  std::unique_ptr<SolidModel> model_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::unique_ptr<fem::XdmfWriter> fields_;
  std::unique_ptr<fem::WatchPointWriter> watch_;
  int interfaceLoad_ = -1;
  std::unique_ptr<std::ofstream> interfaceLoadFile_;
};

/// Standalone run: static (load steps) or dynamic to time.end with step time.window.
/// Returns the number of steps taken.
int runStandalone(SolidFeCase& problem);

} // namespace systole::solid
