#include "Tube1dSettings.hpp"

#include "common/yaml/Settings.hpp"
#include "common/yaml/SceneParticipant.hpp"

namespace systole::fluid {

Tube1dSettings Tube1dSettings::read(const yaml::Settings& node) {
  const Tube1dSettings defaults;
  Tube1dSettings result;
  result.length = node.number("length", defaults.length, yaml::Range::positive());
  result.cells = node.integer("cells", defaults.cells, yaml::Range::atLeast(2));
  result.density = node.number("density", defaults.density, yaml::Range::positive());
  result.timeStep = node.number("time-step", defaults.timeStep, yaml::Range::positive());

  const yaml::Settings inlet = node.child("inlet-velocity");
  // A negative mean would turn the inlet into an outlet, which the boundary treatment (and the
  // upwinding's orientation) do not cover.
  result.inlet.mean = inlet.number("mean", defaults.inlet.mean, yaml::Range::nonNegative());
  result.inlet.amplitude =
      inlet.number("amplitude", defaults.inlet.amplitude, yaml::Range::nonNegative());
  result.inlet.period = inlet.number("period", defaults.inlet.period, yaml::Range::positive());
  inlet.finish();

  const yaml::Settings wall = node.child("wall");
  result.wall = tube::TubeLawParameters::read(wall);
  wall.finish();

  node.finish();
  return result;
}

Tube1dSettings Tube1dSettings::fromScene(const yaml::Settings& scene,
                                         const std::string& participant) {
  return readModelSettings(scene, participant, "tube-1d", "systole-fluid", &Tube1dSettings::read);
}

Tube1dSettings Tube1dSettings::fromScene(const std::string& scenePath,
                                         const std::string& participant) {
  return fromScene(yaml::Settings::loadFile(scenePath), participant);
}

} // namespace systole::fluid
