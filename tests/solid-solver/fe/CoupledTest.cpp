// systole-solid (model solid-fe) coupled end to end: `systole run` starts the real coupler, a
// participant that writes a prescribed uniform Pressure (participants/pressure_writer.cpp) and
// the solid, serial-implicit, so every window is iterated twice (the second iteration repeats the
// first from the restored checkpoint: the Displacement is then unchanged and converged). The
// solid's tip displacement after every window must be the standalone run's with the same
// pressure on the same group, to solver tolerance (Newton stops at 1e-10); and the pressure
// must have mattered (the answer without it differs). The solid also writes DisplacementDelta:
// at every window end it must be that window's change of Displacement, as the coupler records
// both at the tip vertex (output.watch on the solid's mesh).
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::vector<double>> readRows(const fs::path& path) { return systole::test::readCsvRows(path).rows; }

constexpr double pressure = 200; // [Pa] on the free boundary: 4 N/m axial, well below buckling (22 N/m)

// The solid's settings (indented for participants.Solid.settings); `surface` adds the pressure
// as a prescribed load (standalone) instead of reading it (coupled).
std::string solidSettings(const fs::path& out, bool coupled, bool withPressure) {
  const fs::path root = SYSTOLE_SOURCE_DIR;
  std::ostringstream s;
  s << "      mesh: {file: " << (root / "meshes/solid/turek-hron-csm.geo").string() << ", order: 2, size: 0.01}\n"
    << "      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}\n"
    << "      boundary: [{group: clamp, type: fixed}]\n"
    << "      loads:\n        gravity: [0, -2]\n";
  if (!coupled && withPressure)
    s << "        surface: [{group: interface, type: pressure, value: " << pressure << ", follower: true}]\n";
  s << "      time: {scheme: newmark}\n"
    << "      newton: {residual-tolerance: 1.0e-10, increment-tolerance: 1.0e-10}\n";
  if (coupled) s << "      interface: interface\n      read-data: Pressure\n";
  s << "      output: {dir: " << out.string() << ", every: 0, watch: [{name: A, point: [0.6, 0.2, 0]}]}\n";
  return s.str();
}

const char* timeSection = "time: {window: 0.005, end: 0.05}\n"; // 10 windows

std::vector<std::vector<double>> runStandalone(const fs::path& dir, const std::string& name, bool withPressure) {
  const fs::path scene = dir / (name + ".yaml"), out = dir / name;
  std::ofstream(scene) << "scene: " << name << "\n" << timeSection
                       << "participants:\n  Solid:\n    solver: systole-solid\n    model: solid-fe\n"
                          "    mesh: Solid-Interface\n    settings:\n"
                       << solidSettings(out, false, withPressure);
  const std::string command = "timeout 60 " SYSTOLE_BIN_DIR "/systole-solid --standalone " + scene.string() +
                              " > " + (dir / (name + ".log")).string() + " 2>&1";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
  return readRows(out / "watch-A.csv");
}

} // namespace

TEST_CASE("solid-fe coupled serial-implicit to a prescribed pressure reproduces its standalone run",
          "[integration][solid]") {
  const fs::path dir = fs::temp_directory_path() / ("systole-solid-coupled-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "coupled.yaml", solidOut = dir / "solid", runOut = dir / "run";
  std::ofstream(scene)
      << "scene: solid-coupled\n" << timeSection
      << "participants:\n"
         "  Writer:\n    solver: " SYSTOLE_BIN_DIR "/systole-test-pressure-writer\n"
         "    model: uniform-pressure\n    mesh: Writer-Nodes\n"
         "    settings: {pressure: " << pressure << ", points: [[0.3, 0.21, 0], [0.6, 0.2, 0], [0.45, 0.19, 0]]}\n"
         "  Solid:\n    solver: systole-solid\n    model: solid-fe\n    mesh: Solid-Interface\n    settings:\n"
      << solidSettings(solidOut, true, true)
      << "coupling:\n  scheme: serial-implicit\n  order: [Writer, Solid]\n  exchange:\n"
         "    - {data: Pressure, from: Writer, to: Solid}\n"
         "    - {data: Displacement, from: Solid, to: Writer}\n"
         "    - {data: DisplacementDelta, from: Solid, to: Writer}\n"
         "  convergence:\n    - {data: Displacement, relative: 1.0e-8}\n"
         "  max-iterations: 10\n  on-max-iterations: abort\n"
         "output:\n  dir: " << runOut.string() << "\n"
         "  watch: [{name: tip, mesh: Solid-Interface, point: [0.6, 0.2, 0]}]\n";
  const std::string command = "timeout 90 " SYSTOLE_BIN_DIR "/systole run " + scene.string() + " > " +
                              (dir / "run.log").string() + " 2>&1";
  INFO(command << " (log: " << (dir / "run.log").string() << ")");
  REQUIRE(std::system(command.c_str()) == 0);

  const auto coupled = readRows(solidOut / "watch-A.csv");
  const auto standalone = runStandalone(dir, "standalone", true);
  const auto unloaded = runStandalone(dir, "gravity-only", false);
  REQUIRE(coupled.size() == 11); // t = 0 and each of the 10 windows
  REQUIRE(standalone.size() == coupled.size());
  for (std::size_t i = 0; i < coupled.size(); ++i) {
    INFO("row " << i);
    CHECK(coupled[i][0] == Approx(standalone[i][0]).margin(1e-12));
    for (int k = 1; k <= 2; ++k) CHECK(coupled[i][k] == Approx(standalone[i][k]).epsilon(1e-7).margin(1e-12));
  }
  // The pressure moved the tip (its net force on the free boundary is axial): ux differs.
  CHECK(std::abs(standalone.back()[1] - unloaded.back()[1]) > 1e-5);

  // Every window converged in at least two iterations (the repeat exercised the checkpoint).
  const auto iterations = readRows(runOut / "iterations.csv");
  REQUIRE(iterations.size() == 10);
  for (const auto& row : iterations) {
    CHECK(row.at(2) >= 2);
    CHECK(row.at(3) == 1.0);
  }
  // The coupler's watch at the tip vertex: window,time, then every data on that mesh (12 digits).
  // Row w holds window w's end, so its delta is the change from row w-1 (from zero in window 1).
  const auto tipTable = systole::test::readCsvRows(runOut / "watch-tip.csv");
  const auto& names = tipTable.header;
  auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t u[2] = {column("Displacement_x"), column("Displacement_y")};
  const std::size_t du[2] = {column("DisplacementDelta_x"), column("DisplacementDelta_y")};
  const auto& tip = tipTable.rows;
  REQUIRE(tip.size() == 10);
  for (std::size_t w = 0; w < tip.size(); ++w) {
    INFO("window " << w + 1);
    for (int k = 0; k < 2; ++k) {
      const double before = w == 0 ? 0.0 : tip[w - 1][u[k]];
      CHECK(tip[w][du[k]] == Approx(tip[w][u[k]] - before).epsilon(1e-9).margin(1e-13));
    }
  }
  CHECK(std::abs(tip.back()[du[0]]) + std::abs(tip.back()[du[1]]) > 1e-7); // the tip still moves
  if (!std::getenv("SYSTOLE_KEEP_TEST_FILES")) fs::remove_all(dir);
}
