// systole-fluid (navier-stokes, a 2D channel with a windkessel outlet) coupled serial-implicitly,
// through `systole run` and the real coupler, to a dummy "solid" (systole-test-wall-dummy) that
// writes a prescribed Displacement on the top wall. The fluid is first in the order, so each
// window's first iteration runs on the previous window's wall and is repeated from the checkpoint
// (restore exercised every window); the converged flow must then be the one of the standalone run
// with the same wall motion (`systole-fluid --standalone`, wall-motion setting): watch-point
// velocity and pressure to 1e-8 relative (both Newton-converged to 1e-10), and the Pressure the
// dummy received at the wall vertex x = 0.05 equal to the standalone wall pressure there.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Transport.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace systole::test;

namespace {

std::string fluidScene(const std::string& dir) {
  std::ostringstream s;
  s << "scene: fluid-coupled\ntime: {window: 0.005, end: 0.02}\n"
    << "participants:\n"
    << "  Fluid:\n    solver: systole-fluid\n    model: navier-stokes\n    mesh: Fluid-Wall\n"
    << "    settings:\n"
    << "      mesh: " << source("meshes/fluid/channel.geo") << "\n"
    << "      density: 1060\n      viscosity: 0.0035\n      time-step: 0.005\n"
    << "      linear-solver: direct\n      nonlinear-tolerance: 1.0e-10\n"
    << "      boundaries:\n"
    << "        inlet: {type: velocity-inlet, peak: 0.3, time: {type: ramp, duration: 0.01}}\n"
    << "        outlet: {type: windkessel, resistance: 1.0e4, distal-resistance: 1.0e5, "
       "compliance: 1.0e-5}\n"
    << "        top: {type: wall}\n        bottom: {type: wall}\n"
    << "      mesh-motion: {method: harmonic}\n"
    // Used by --standalone only; the coupled run reads the dummy's Displacement instead.
    << "      wall-motion: {group: top, amplitude: 2.0e-4, period: 0.035}\n"
    << "      interface: {group: top, write: pressure}\n"
    << "      output: {dir: " << dir << "/fluid, every: 0, watch: {mid: [0.05, 0.005, 0], "
       "wall: [0.05, 0.01, 0]}}\n"
    << "  Wall:\n    solver: systole-test-wall-dummy\n    model: prescribed-wall\n"
    << "    mesh: Wall-Nodes\n"
    << "    settings: {amplitude: 2.0e-4, period: 0.035, x0: 0, x1: 0.1, y: 0.01, vertices: 11, "
       "record: " << dir << "/wall-pressure.csv}\n"
    << "coupling:\n  scheme: serial-implicit\n  order: [Fluid, Wall]\n  exchange:\n"
    << "    - {data: Pressure, from: Fluid, to: Wall, mapping: nearest-neighbor}\n"
    << "    - {data: Displacement, from: Wall, to: Fluid, mapping: nearest-neighbor}\n"
    << "  convergence:\n    - {data: Pressure, relative: 1.0e-9}\n"
    << "    - {data: Displacement, absolute: 1.0e-15}\n"
    << "  max-iterations: 10\n  on-max-iterations: abort\n"
    << "output:\n  dir: " << dir << "/coupler\n";
  const std::string path = dir + "/scene.yaml";
  std::ofstream(path) << s.str();
  return path;
}

} // namespace

TEST_CASE("navier-stokes fluid coupled implicitly to a prescribed wall equals its standalone run",
          "[integration][fluid]") {
  const std::string dir = freshDir("fluid-coupled-" + std::to_string(getpid()));
  const std::string scene = sceneFor(fluidScene(dir), dir);
  // Bounded generously: about 7 s in a Release build, 45 s under the CI sanitizers at load 2.
  auto run = runToEnd(bin("systole"), {"run", scene}, {}, 150);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  const std::string coupled = dir + "/coupled";
  std::filesystem::rename(dir + "/fluid", coupled);
  auto alone = runToEnd(bin("systole-fluid"), {"--standalone", scene, "--participant", "Fluid"}, {}, 150);
  INFO(alone.out << alone.err);
  REQUIRE(alone.status.success());

  // Every window converged, after at least one repetition from the checkpoint.
  const auto iterations = readCsv(dir + "/coupler/iterations.csv");
  REQUIRE(iterations.at("iterations").size() == 4);
  for (std::size_t w = 0; w < 4; ++w) {
    CHECK(iterations.at("converged")[w] == 1.0);
    CHECK(iterations.at("iterations")[w] >= 2.0);
  }

  for (const std::string point : {"mid", "wall"}) {
    const auto a = readCsvRows(coupled + "/watch-" + point + ".csv", true).rows;
    const auto b = readCsvRows(dir + "/fluid/watch-" + point + ".csv", true).rows;
    REQUIRE(a.size() == 4);     // each window end
    REQUIRE(b.size() == 5);     // t = 0 and each step
    for (std::size_t column = 1; column < b.front().size(); ++column) {
      double scale = 0.0;
      for (const auto& row : b) scale = std::max(scale, std::abs(row[column]));
      REQUIRE(scale > 0.0);
      for (std::size_t r = 0; r < a.size(); ++r) {
        INFO("watch " << point << ", window " << r + 1 << ", column " << column);
        CHECK(a[r][0] == Approx(b[r + 1][0]));
        CHECK(std::abs(a[r][column] - b[r + 1][column]) <= 1e-8 * scale);
      }
    }
  }

  // The Pressure the coupler delivered: vertex 5 of the dummy is at x = 0.05 on the wall, a
  // fluid mesh vertex (nearest-neighbour mapping takes its value unchanged).
  const auto received = readCsvRows(dir + "/wall-pressure.csv", false).rows;
  const auto wall = readCsvRows(dir + "/fluid/watch-wall.csv", true).rows;
  REQUIRE(received.size() == 4);
  const int p = static_cast<int>(wall.front().size()) - 1; // last column: pressure
  double scale = 0.0;
  for (const auto& row : wall) scale = std::max(scale, std::abs(row[p]));
  for (std::size_t r = 0; r < received.size(); ++r) {
    INFO("window " << r + 1);
    REQUIRE(received[r].size() == 12);
    CHECK(received[r][0] == Approx(wall[r + 1][0]));
    CHECK(std::abs(received[r][1 + 5] - wall[r + 1][p]) <= 1e-8 * scale);
  }
  std::filesystem::remove_all(dir);
}
