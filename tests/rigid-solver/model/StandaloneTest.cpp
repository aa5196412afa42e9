// Standalone runs through the library: time section, output directory and the trajectory files.
#include "rigid-solver/model/Standalone.hpp"

#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace systole::rigid;

namespace {

std::string writeScene(const std::string& name, const std::string& time) {
  const auto dir = std::filesystem::temp_directory_path() / ("systole-rigid-unit-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.yaml").string();
  std::ofstream(path) << "scene: unit\ntime: " << time << "\noutput: {dir: " << (dir / "out").string()
                      << "}\nparticipants:\n  Ball:\n    solver: systole-rigid\n    model: rigid-6dof\n"
                      << "    mesh: Ball-Surface\n    settings:\n      gravity: [0, 0, -10]\n"
                      << "      output-every: 2\n      bodies:\n        - {name: ball, mass: 2, "
                      << "inertia: [1, 1, 1], initial: {velocity: [1, 0, 0]}}\n";
  return path;
}

} // namespace

TEST_CASE("standalone: a falling body, every second step written", "[rigid][standalone]") {
  ::unsetenv("SYSTOLE_OUTPUT_DIR");
  const std::string scene = writeScene("fall", "{window: 0.1, end: 1.0}");
  const StandaloneRun run = loadStandalone(scene, "Ball");
  CHECK(run.steps == 10);
  CHECK(run.timeStep == 0.1);
  const StandaloneSummary summary = runStandalone(run);
  REQUIRE(summary.files.size() == 1);
  CHECK(summary.files[0] == run.outputDirectory + "/trajectory-ball.csv");
  const auto table = systole::test::readCsvRows(summary.files[0]);
  std::string header;
  for (const auto& name : table.header) header += (header.empty() ? "" : ",") + name;
  CHECK(header == "time,x,y,z,qw,qx,qy,qz,omega_x,omega_y,omega_z,angle,kinetic,potential,Lx,Ly,Lz");
  CHECK(table.rows.size() == 6); // t = 0, 0.2, ..., 1.0
  REQUIRE(!table.rows.empty());
  const std::vector<double>& v = table.rows.back();
  REQUIRE(v.size() == 17);
  CHECK(v[0] == Approx(1.0));
  CHECK(v[1] == Approx(1.0).epsilon(1e-12));  // x = v t
  CHECK(v[3] == Approx(-5.0).epsilon(1e-12)); // z = -g t²/2 (Houbolt is exact here)
  CHECK(v[12] + v[13] == Approx(0.5 * 2 * 1.0).epsilon(1e-12)); // energy: falls, no loss
}

TEST_CASE("standalone: $SYSTOLE_OUTPUT_DIR wins, and the time section is checked",
          "[rigid][standalone]") {
  const std::string scene = writeScene("env", "{window: 0.1, end: 0.25}");
  CHECK_THROWS_WITH(loadStandalone(scene, "Ball"), Catch::Contains("whole number of time windows"));
  CHECK_THROWS_WITH(loadStandalone(scene, "Bal"), Catch::Contains("did you mean 'Ball'?"));
  const std::string fine = writeScene("env2", "{window: 0.1, end: 0.2}");
  ::setenv("SYSTOLE_OUTPUT_DIR", "/tmp/systole-rigid-unit-env-out", 1);
  CHECK(loadStandalone(fine, "Ball").outputDirectory == "/tmp/systole-rigid-unit-env-out");
  ::unsetenv("SYSTOLE_OUTPUT_DIR");
}
