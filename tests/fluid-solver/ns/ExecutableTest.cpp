// systole-fluid as a process: a standalone navier-stokes run with moving walls (2 steps of the
// channel scene) exits 0 and writes watch-point rows with finite values, the XDMF field file and
// the output.forces rows;
// --check validates a coupled participant; a misspelt key exits 2 naming the file, line and key.
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kBin = SYSTOLE_BIN_DIR "/systole-fluid";

std::string scene(const std::string& dir, const std::string& extraSetting, double end) {
  std::ostringstream s;
  s << "scene: fluid-test\ntime: {window: 0.005, end: " << end << "}\n"
    << "participants:\n  Fluid:\n    solver: systole-fluid\n    model: navier-stokes\n"
    << "    mesh: Fluid-Wall\n    settings:\n"
    << "      mesh: " << SYSTOLE_SOURCE_DIR << "/meshes/fluid/channel.geo\n"
    << "      density: 1060\n      viscosity: 0.0035\n      time-step: 0.005\n"
    << "      boundaries:\n"
    << "        inlet: {type: velocity-inlet, peak: 0.3, time: {type: ramp, duration: 0.01}}\n"
    << "        outlet: {type: windkessel, resistance: 1.0e4, distal-resistance: 1.0e5, "
       "compliance: 1.0e-5}\n"
    << "        top: {type: wall}\n        bottom: {type: wall}\n"
    << "      mesh-motion: {method: harmonic}\n"
    << "      wall-motion: {group: top, amplitude: 2.0e-4, period: 0.04}\n"
    << "      interface: {group: top, write: pressure}\n"
    << "      output: {dir: " << dir << ", every: 1, watch: {mid: [0.05, 0.005, 0]}, "
       "forces: {walls: [top, bottom]}}\n"
    << extraSetting;
  const std::string path = dir + "/scene.yaml";
  std::filesystem::create_directories(dir);
  std::ofstream(path) << s.str();
  return path;
}

// `workDir`: the directory the process runs in (default: the test's own).
int run(const std::string& arguments, const std::string& log, const std::string& workDir = ".") {
  const int status = std::system(
      ("cd " + workDir + " && timeout 100 " + kBin + " " + arguments + " > " + log + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

TEST_CASE("systole-fluid --standalone: moving-wall channel writes fields and watch points") {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("systole-fluid-standalone-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const std::string path = scene(dir, "", 0.01);
  REQUIRE(run("--standalone " + path, dir + "/log.txt") == 0);
  const auto watch = systole::test::readCsvRows(dir + "/watch-mid.csv");
  REQUIRE(watch.rows.size() == 3); // t = 0 and two steps
  // The last row: time 0.01 and a forward velocity below the inlet peak.
  const std::vector<double>& values = watch.rows.back();
  REQUIRE(values.size() == 4);
  CHECK(values[0] == Approx(0.01));
  CHECK(values[1] > 0.0);
  CHECK(values[1] < 0.3);
  for (double v : values) CHECK(std::isfinite(v));
  CHECK(std::filesystem::exists(dir + "/fluid.xdmf"));
  // output.forces: one row per step (none at t = 0) of four finite numbers, the force non-zero.
  const auto forces = systole::test::readCsvRows(dir + "/forces-walls.csv");
  REQUIRE(forces.rows.size() == 2);
  CHECK(forces.header == std::vector<std::string>{"time", "fx", "fy", "fz"});
  const std::vector<double>& force = forces.rows.back();
  REQUIRE(force.size() == 4);
  CHECK(force[0] == Approx(0.01));
  for (double v : force) CHECK(std::isfinite(v));
  CHECK(std::hypot(force[1], force[2]) > 0.0);
  CHECK(force[3] == 0.0);
  CHECK(systole::test::readText(dir + "/log.txt").find("min Jacobian") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("systole-fluid: --check accepts a coupled scene, a misspelt key exits 2") {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("systole-fluid-check-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  CHECK(run("--scene " + scene(dir, "", 0.01) + " --participant Fluid --check", dir + "/a.txt") == 0);
  const std::string bad = scene(dir, "      time-stepp: 0.001\n", 0.01);
  CHECK(run("--scene " + bad + " --participant Fluid --check", dir + "/b.txt") == 2);
  const std::string message = systole::test::readText(dir + "/b.txt");
  CHECK(message.find("time-stepp") != std::string::npos);
  CHECK(message.find("scene.yaml:") != std::string::npos);
  // A mesh file that is not there is named on its key, with the directory paths are taken from.
  std::string text = systole::test::readText(scene(dir, "", 0.01));
  const std::string real = std::string(SYSTOLE_SOURCE_DIR) + "/meshes/fluid/channel.geo";
  text.replace(text.find(real), real.size(), "../meshes/fluid/chanel.geo");
  std::ofstream(dir + "/missing.yaml") << text;
  CHECK(run("--scene " + dir + "/missing.yaml --participant Fluid --check", dir + "/c.txt") == 2);
  const std::string missing = systole::test::readText(dir + "/c.txt");
  INFO(missing);
  CHECK(missing.find("missing.yaml:") != std::string::npos);
  CHECK(missing.find("settings.mesh: no file") != std::string::npos);
  CHECK(missing.find("chanel.geo (a relative path is taken from the scene file's directory)") !=
        std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("systole-fluid --standalone runs the shipped configs/fluid-channel-standalone.yaml as it is") {
  // Its output dir (out/fluid-channel-standalone) is relative to the working directory: run it in
  // a fresh one. 20 steps of 5 ms, the inlet pulsing about 0.3 m/s peak.
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("systole-fluid-channel-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string scenePath = SYSTOLE_SOURCE_DIR "/configs/fluid-channel-standalone.yaml";
  REQUIRE(run("--standalone " + scenePath, dir + "/log.txt", dir) == 0);
  const std::string out = dir + "/out/fluid-channel-standalone";
  CHECK(std::filesystem::exists(out + "/fluid.xdmf"));
  for (const char* watch : {"mid", "outlet"}) {
    INFO(watch);
    const auto rows = systole::test::readCsvRows(out + "/watch-" + watch + ".csv").rows;
    REQUIRE(rows.size() == 21); // t = 0 and 20 steps
    const std::vector<double>& values = rows.back();
    REQUIRE(values.size() == 4);
    CHECK(values[0] == Approx(0.1));
    CHECK(values[1] > 0.0); // forward flow on the axis, below the inlet's pulse peak 0.45
    CHECK(values[1] < 0.45);
    for (double v : values) CHECK(std::isfinite(v));
  }
}
