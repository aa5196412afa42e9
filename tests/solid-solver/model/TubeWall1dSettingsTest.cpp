// Settings of tube-wall-1d as read from a scene: defaults, every key, and the errors a user sees.
#include "common/Error.hpp"
#include "common/yaml/Settings.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "solid-solver/model/TubeWall1d.hpp"

#include <catch2/catch.hpp>

#include <string>

using systole::solid::TubeWall1dSettings;

namespace {
// Reads participant Solid of a scene held in memory.
TubeWall1dSettings readSolid(const std::string& settingsYaml,
                             const std::string& model = "tube-wall-1d") {
  const std::string text = "participants:\n"
                           "  Solid:\n"
                           "    model: " +
                           model +
                           "\n"
                           "    mesh: Solid-Nodes\n" +
                           settingsYaml;
  return TubeWall1dSettings::fromScene(systole::yaml::Settings::loadString(text, "scene.yaml"),
                                       "Solid");
}
} // namespace

TEST_CASE("tube-wall-1d settings default to the benchmark", "[settings]") {
  const auto s = readSolid("");
  CHECK(s.length == 10.0);
  CHECK(s.cells == 100);
  CHECK(s.wall.youngModulus == 1e4);
  CHECK(s.wall.area == 1.0);
  CHECK(s.wall.pressure == 0.0);
}

TEST_CASE("tube-wall-1d settings read every key", "[settings]") {
  const auto s = readSolid("    settings: {length: 2, cells: 8, young-modulus: 3e5, area: 0.5,"
                           " pressure: 10}\n");
  CHECK(s.length == 2.0);
  CHECK(s.cells == 8);
  CHECK(s.wall.youngModulus == 3e5);
  CHECK(s.wall.area == 0.5);
  CHECK(s.wall.pressure == 10.0);
}

TEST_CASE("tube-wall-1d settings errors name the key and line", "[settings]") {
  CHECK_THROWS_WITH(readSolid("    settings: {young-modulos: 1e4}\n"),
                    Catch::Contains("unknown key 'young-modulos'") &&
                        Catch::Contains("did you mean 'young-modulus'"));
  CHECK_THROWS_WITH(readSolid("    settings:\n      cells: 0\n"),
                    Catch::Contains("scene.yaml:6:") && Catch::Contains("cells") &&
                        Catch::Contains(">= 1"));
  CHECK_THROWS_WITH(readSolid("    settings: {area: -1}\n"), Catch::Contains("area"));
  CHECK_THROWS_WITH(readSolid("    settings: {pressure: 20000}\n"),
                    Catch::Contains("pressure") && Catch::Contains("singular"));
  CHECK_THROWS_WITH(readSolid("", "tube-1d"),
                    Catch::Contains("model") && Catch::Contains("tube-wall-1d"));
  // Two mistakes at once: both are reported, one per line.
  CHECK_THROWS_WITH(readSolid("    settings: {length: 0, cell: 3}\n"),
                    Catch::Contains("length") && Catch::Contains("'cell'"));
  CHECK_THROWS_AS(readSolid("    settings: {length: 0}\n"), systole::ConfigError);
}

TEST_CASE("a missing participant is reported with the names the scene has", "[settings]") {
  const auto scene =
      systole::yaml::Settings::loadString("participants:\n  Fluid: {model: tube-1d, mesh: F}\n  "
                                          "Solid: {model: tube-wall-1d, mesh: S}\n",
                                          "scene.yaml");
  CHECK_THROWS_WITH(systole::findSceneParticipant(scene, "Solido"),
                    Catch::Contains("'Solido'") && Catch::Contains("Fluid Solid") &&
                        Catch::Contains("did you mean 'Solid'"));
  const auto entry = systole::findSceneParticipant(scene, "Solid");
  CHECK(entry.mesh == "S");
  CHECK(entry.model == "tube-wall-1d");
}
