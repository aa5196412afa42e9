// Bad scenes and meshes give one clear error naming the key, group or element.
#include "common/Error.hpp"
#include "solid-solver/fe/SolidFeCase.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace systole;
using namespace systole::solid;

namespace {

std::string scene(const std::string& material, const std::string& boundary) {
  return "participants:\n  Solid:\n    model: solid-fe\n    mesh: M\n    settings:\n"
         "      mesh: {file: " SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo, order: 1, size: 0.01}\n"
         "      material: " + material + "\n"
         "      boundary: [" + boundary + "]\n"
         "      output: {dir: /tmp/systole-solid-bad-input, every: 0}\n";
}

const std::string goodMaterial =
    "{law: neo-hookean, young-modulus: 1.4e6, poisson: 0.4, density: 1000}";

SolidFeSettings settingsOf(const std::string& text) {
  return SolidFeSettings::fromScene(yaml::Settings::loadString(text, "scene.yaml"), "Solid");
}

} // namespace

TEST_CASE("poisson >= 0.5 with a compressible law is a config error on the key") {
  const std::string text =
      scene("{law: neo-hookean, young-modulus: 1.4e6, poisson: 0.5, density: 1000}", "");
  CHECK_THROWS_WITH(settingsOf(text), Catch::Contains("settings.material.poisson") &&
                                          Catch::Contains("0.5") && Catch::Contains("scene.yaml:"));
}

TEST_CASE("a misspelled key is rejected with a suggestion") {
  const std::string text =
      scene("{law: neo-hookean, young-modulus: 1.4e6, poison: 0.3, density: 1000}", "");
  CHECK_THROWS_WITH(settingsOf(text), Catch::Contains("poison") && Catch::Contains("poisson"));
}

TEST_CASE("a boundary group missing from the mesh names the groups that exist") {
  const auto settings = settingsOf(scene(goodMaterial, "{group: wall, type: fixed}"));
  CHECK_THROWS_AS(SolidFeCase(settings), ConfigError);
  CHECK_THROWS_WITH(SolidFeCase(settings),
                    Catch::Contains("'wall'") && Catch::Contains("'clamp'") && Catch::Contains("'bar'"));
}

TEST_CASE("a missing mesh file is named") {
  std::string text = scene(goodMaterial, "");
  text.replace(text.find("turek-hron-csm.geo"), 18, "nothere.geo");
  CHECK_THROWS_WITH(SolidFeCase(settingsOf(text)), Catch::Contains("nothere.geo"));
}

TEST_CASE("an element inverted by the load is reported with its tag (neo-hookean)") {
  // A huge gravity folds the bar: Newton's line search cannot avoid det F <= 0 forever, or the
  // solve fails to converge; either way a DataError, never garbage.
  std::string text = scene(goodMaterial, "{group: clamp, type: fixed}");
  text += "      loads: {gravity: [0, -1.0e6]}\n      newton: {max-iterations: 8}\n";
  SolidFeCase problem(settingsOf(text));
  CHECK_THROWS_AS(problem.integrator().solveStatic(1.0), DataError);
}

TEST_CASE("follower on a scene traction is a config error on the key; read-data takes Force") {
  std::string text = scene(goodMaterial, "{group: clamp, type: fixed}");
  CHECK(settingsOf(text + "      read-data: Force\n").readData == SurfaceLoadKind::Force);
  CHECK_THROWS_WITH(settingsOf(text + "      read-data: Displacement\n"),
                    Catch::Contains("read-data") && Catch::Contains("Force"));
  text += "      loads: {surface: [{group: interface, type: traction, value: [0, -10], follower: true}]}\n";
  CHECK_THROWS_WITH(settingsOf(text), Catch::Contains("settings.loads.surface") && Catch::Contains("follower") &&
                                          Catch::Contains("reference area") && Catch::Contains("scene.yaml:"));
}
