// (e) Settings of tube-1d from a scene: defaults, every key, and errors that name the key.
#include "common/yaml/Settings.hpp"
#include "common/Error.hpp"
#include "fluid-solver/model/Tube1dSettings.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using systole::fluid::Tube1dSettings;

namespace {
Tube1dSettings readFluid(const std::string& settingsYaml, const std::string& model = "tube-1d") {
  const std::string text = "participants:\n"
                           "  Fluid:\n"
                           "    model: " +
                           model +
                           "\n"
                           "    mesh: Fluid-Nodes\n" +
                           settingsYaml;
  return Tube1dSettings::fromScene(systole::yaml::Settings::loadString(text, "scene.yaml"),
                                   "Fluid");
}
} // namespace

TEST_CASE("tube-1d settings default to the benchmark", "[settings]") {
  const auto s = readFluid("");
  CHECK(s.length == 10.0);
  CHECK(s.cells == 100);
  CHECK(s.density == 1.0);
  CHECK(s.inlet.mean == 10.0);
  CHECK(s.inlet.amplitude == 3.0);
  CHECK(s.inlet.period == 0.2);
  CHECK(s.wall.youngModulus == 1e4);
  CHECK(s.wall.area == 1.0);
  CHECK(s.wall.pressure == 0.0);
  CHECK(std::isinf(s.timeStep));
  CHECK(s.inlet.at(0.05) == Approx(13.0)); // a quarter period: the peak
}

TEST_CASE("tube-1d settings read every key", "[settings]") {
  const auto s = readFluid("    settings:\n"
                           "      length: 5\n"
                           "      cells: 50\n"
                           "      density: 1000\n"
                           "      inlet-velocity: {mean: 0.3, amplitude: 0.1, period: 0.8}\n"
                           "      wall: {young-modulus: 3e5, area: 2e-4, pressure: 100}\n"
                           "      time-step: 0.002\n");
  CHECK(s.length == 5.0);
  CHECK(s.cells == 50);
  CHECK(s.density == 1000.0);
  CHECK(s.inlet.mean == 0.3);
  CHECK(s.inlet.amplitude == 0.1);
  CHECK(s.inlet.period == 0.8);
  CHECK(s.wall.youngModulus == 3e5);
  CHECK(s.wall.area == 2e-4);
  CHECK(s.wall.pressure == 100.0);
  CHECK(s.timeStep == 0.002);
}

TEST_CASE("tube-1d settings errors name the key", "[settings]") {
  using Catch::Contains;
  CHECK_THROWS_AS(readFluid("    settings: {lenght: 10}\n"), systole::ConfigError);
  CHECK_THROWS_WITH(readFluid("    settings: {lenght: 10}\n"),
                    Contains("unknown key 'lenght'") && Contains("did you mean 'length'"));
  CHECK_THROWS_WITH(readFluid("    settings:\n      cells: 1\n"),
                    Contains("scene.yaml:6:") && Contains("cells") && Contains(">= 2"));
  CHECK_THROWS_WITH(readFluid("    settings: {density: 0}\n"), Contains("density"));
  CHECK_THROWS_WITH(readFluid("    settings: {inlet-velocity: {mean: 10, amplitud: 3}}\n"),
                    Contains("inlet-velocity.amplitud"));
  CHECK_THROWS_WITH(readFluid("    settings: {inlet-velocity: {period: 0}}\n"),
                    Contains("inlet-velocity.period") && Contains("> 0"));
  CHECK_THROWS_WITH(readFluid("    settings: {wall: {young-modulus: -1}}\n"),
                    Contains("wall.young-modulus"));
  CHECK_THROWS_WITH(readFluid("    settings: {wall: {pressure: 1e5}}\n"),
                    Contains("wall.pressure") && Contains("singular"));
  CHECK_THROWS_WITH(readFluid("    settings: {time-step: -0.1}\n"), Contains("time-step"));
  CHECK_THROWS_WITH(readFluid("", "tube-wall-1d"),
                    Contains("model 'tube-wall-1d'") && Contains("systole-fluid"));
  // All mistakes at once, one line each.
  CHECK_THROWS_WITH(readFluid("    settings: {cells: 0, lenght: 1, wall: {area: 0}}\n"),
                    Contains("cells") && Contains("lenght") && Contains("wall.area"));
}

TEST_CASE("tube-1d settings load from a scene file", "[settings]") {
  const std::string path = "tube1d-settings-test.yaml";
  {
    std::ofstream out(path);
    out << "participants:\n"
           "  Fluid: {model: tube-1d, mesh: Fluid-Nodes, settings: {cells: 20}}\n";
  }
  const auto s = Tube1dSettings::fromScene(path, "Fluid");
  std::remove(path.c_str());
  CHECK(s.cells == 20);
  CHECK_THROWS_AS(Tube1dSettings::fromScene("no-such-scene.yaml", "Fluid"), systole::ConfigError);
}
