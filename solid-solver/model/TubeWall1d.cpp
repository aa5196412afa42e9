#include "TubeWall1d.hpp"

#include "common/yaml/SceneParticipant.hpp"
#include "common/Error.hpp"
#include "common/yaml/Settings.hpp"

#include <cassert>
#include <sstream>

namespace systole::solid {

TubeWall1dSettings TubeWall1dSettings::read(const yaml::Settings& node) {
  TubeWall1dSettings defaults;
  TubeWall1dSettings result;
  result.length = node.number("length", defaults.length, yaml::Range::positive());
  result.cells = node.integer("cells", defaults.cells, yaml::Range::atLeast(1));
  result.wall = tube::TubeLawParameters::read(node);
  node.finish();
  return result;
}

TubeWall1dSettings TubeWall1dSettings::fromScene(const yaml::Settings& scene,
                                                 const std::string& participant) {
  return readModelSettings(scene, participant, "tube-wall-1d", "systole-solid",
                           &TubeWall1dSettings::read);
}

TubeWall1dSettings TubeWall1dSettings::fromScene(const std::string& scenePath,
                                                 const std::string& participant) {
  return fromScene(yaml::Settings::loadFile(scenePath), participant);
}

TubeWall1d::TubeWall1d(const TubeWall1dSettings& settings)
    : settings_(settings), law_(settings.wall) {}

std::vector<double> TubeWall1d::vertexPositions() const {
  std::vector<double> x(vertexCount());
  for (int i = 0; i < vertexCount(); ++i) x[i] = settings_.length * i / settings_.cells;
  return x;
}

void TubeWall1d::solve(std::span<const double> pressure, std::span<double> area) const {
  assert(pressure.size() == area.size());
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    if (!law_.valid(pressure[i])) {
      std::ostringstream message;
      message << "tube-wall-1d: pressure " << pressure[i] << " at vertex " << i
              << " is outside the tube law's range (finite and below 2β = "
              << 2.0 * law_.stiffness() << " Pa); the coupled iteration has probably diverged";
      throw DataError(message.str());
    }
    area[i] = law_.area(pressure[i]);
  }
}

} // namespace systole::solid
