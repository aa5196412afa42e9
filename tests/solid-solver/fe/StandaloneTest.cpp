// The executable in standalone mode on configs/solid-csm1.yaml: exit code 0, a readable XDMF
// file, and a watch-point CSV whose last row is the CSM1 tip displacement within 1 % of
// Turek & Hron (2006) (ux = -7.187e-3, uy = -6.610e-2 m; the scene's 4 mm Tri6 mesh is 0.2 % off).
// Command-line and scene errors exit 2; --check refuses what the coupled run would refuse.
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

TEST_CASE("systole-solid --standalone runs the CSM1 scene and writes its outputs") {
  const std::filesystem::path root = SYSTOLE_SOURCE_DIR;
  const auto out = root / "out" / "solid-csm1";
  std::filesystem::remove_all(out);
  const std::string command = "cd " + root.string() + " && timeout 100 " SYSTOLE_BIN_DIR
                              "/systole-solid --standalone configs/solid-csm1.yaml > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(std::filesystem::exists(out / "fields.xdmf"));
  CHECK(std::filesystem::exists(out / "fields.h5"));
  const auto rows = systole::test::readCsvRows(out / "watch-A.csv").rows;
  REQUIRE(!rows.empty());
  REQUIRE(rows.back().size() >= 3); // time, ux, uy
  const double ux = rows.back()[1], uy = rows.back()[2];
  CHECK(ux == Approx(-7.187e-3).epsilon(0.01));
  CHECK(uy == Approx(-6.610e-2).epsilon(0.01));
}

TEST_CASE("systole-solid exits 2 with a usage line on a bad command line") {
  const std::string command = "timeout 20 " SYSTOLE_BIN_DIR "/systole-solid --bogus > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}

TEST_CASE("systole-solid --check refuses a coupled solid-fe without settings.interface, as the run does") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "systole-solid-no-interface";
  std::filesystem::create_directories(dir);
  const std::filesystem::path scene = dir / "scene.yaml";
  std::ofstream(scene) << "participants:\n  Solid:\n    solver: systole-solid\n    model: solid-fe\n"
                          "    mesh: Solid-Wall\n    settings:\n"
                          "      mesh: {file: " SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo, order: 1}\n"
                          "      material: {law: neo-hookean, young-modulus: 1.4e6, poisson: 0.4, density: 1000}\n"
                          "      boundary: [{group: clamp, type: fixed}]\n";
  for (const std::string mode : {" --check", ""}) {
    const std::string log = (dir / "err.txt").string();
    const std::string command = "timeout 60 " SYSTOLE_BIN_DIR "/systole-solid --scene " + scene.string() +
                                " --participant Solid" + mode + " > /dev/null 2> " + log;
    const int status = std::system(command.c_str());
    INFO("mode '" << mode << "'");
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(err, Catch::Contains("participants.Solid.settings.interface: name the boundary group"));
  }
}
