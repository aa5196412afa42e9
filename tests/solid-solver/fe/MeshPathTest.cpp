// settings.mesh.file is taken from the scene file's directory (as the fluid's mesh), so a scene
// runs from any working directory; a file that is not there is named on its key.
#include "common/Error.hpp"
#include "solid-solver/fe/SolidFeSettings.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace systole;

namespace {

solid::SolidFeSettings read(const std::string& file) {
  const std::string text = "participants:\n  Solid:\n    model: solid-fe\n    mesh: M\n    settings:\n"
                           "      mesh: {file: " + file + ", order: 1}\n"
                           "      material: {law: neo-hookean, young-modulus: 1.4e6, poisson: 0.4}\n";
  // As if the scene were configs/scene.yaml of the source tree.
  return solid::SolidFeSettings::fromScene(
      yaml::Settings::loadString(text, std::string(SYSTOLE_SOURCE_DIR) + "/configs/scene.yaml"), "Solid");
}

} // namespace

TEST_CASE("solid-fe: a relative mesh path is taken from the scene file's directory") {
  const auto settings = read("../meshes/solid/turek-hron-csm.geo");
  CHECK(std::filesystem::equivalent(settings.meshFile,
                                    std::string(SYSTOLE_SOURCE_DIR) + "/meshes/solid/turek-hron-csm.geo"));
  const std::string absolute = std::string(SYSTOLE_SOURCE_DIR) + "/meshes/solid/turek-hron-csm.geo";
  CHECK(read(absolute).meshFile == absolute);
  // The repository-root form, relative to the working directory before, is now a missing file.
  CHECK_THROWS_WITH(read("meshes/solid/turek-hron-csm.geo"),
                    Catch::Contains("scene.yaml:6: participants.Solid.settings.mesh.file: no file ") &&
                        Catch::Contains("/configs/meshes/solid/turek-hron-csm.geo (a relative path is "
                                        "taken from the scene file's directory)"));
}
