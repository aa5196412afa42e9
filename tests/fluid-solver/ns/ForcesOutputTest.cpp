// output.forces: the forces-<name>.csv files hold NavierStokesSolver::force of their groups.
//  (a) A standalone run (runStandalone, as systole-fluid --standalone) of Schäfer–Turek 2D-1,
//      stepped to steady state with BDF1 at Δt = 1e5 s (each step leaves 1/(1 + Δt ν/H²) ≈ 1/600
//      of the slowest transient): the last row equals force({cylinder}) exactly (17 digits), and
//      the drag and lift coefficients read from it match John & Matthies within the 1 % of
//      SchaeferTurekTest.
//  (b) A coupled run (runCoupled) against a scripted coupling with two fluid steps per window and
//      every window repeated once from its checkpoint: one row per completed window, equal to a
//      reference run that takes only the converged steps; the Force data written at each window
//      end sum to the same row (interface write: force).
//  (c) A group the mesh lacks, or one that is no wall, is a one-line error naming the key.
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/ScriptedCoupling.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "tests/support/Csv.hpp"
#include "common/Error.hpp"
#include "fluid-solver/ns/FluidRunLoops.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace systole::fluid::ns;

namespace {

std::string freshDir(const std::string& name) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("systole-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

} // namespace

TEST_CASE("output.forces: a standalone Schaefer-Turek 2D-1 run writes force() per step") {
  const std::string dir = freshDir("forces-standalone");
  const FluidSceneSettings settings = test::readSettings(
      "  density: 1\n  viscosity: 1.0e-3\n  time-step: 1.0e5\n  time-scheme: bdf1\n"
      "  boundaries:\n"
      "    inlet: {type: velocity-inlet, profile: parabolic, peak: 0.3}\n"
      "    walls: {type: wall}\n    cylinder: {type: wall}\n    outlet: {type: traction-free}\n"
      "  output: {dir: " + dir + ", every: 0, forces: {cylinder: [cylinder], all: [cylinder, walls]}}\n");
  FluidRunner runner(settings, test::cylinderChannel(0.02, 0.003));
  runStandalone(runner, 2.0e5);

  const auto table = systole::test::readCsvRows(dir + "/forces-cylinder.csv");
  CHECK(table.header == std::vector<std::string>{"time", "fx", "fy", "fz"});
  REQUIRE(table.rows.size() == 2); // one per step, none at t = 0
  CHECK(table.rows[0][0] == 1.0e5);
  CHECK(table.rows[1][0] == 2.0e5);
  const Eigen::Vector3d force = runner.solver().force({"cylinder"});
  CHECK(table.rows[1][1] == force.x());
  CHECK(table.rows[1][2] == force.y());
  CHECK(table.rows[1][3] == 0.0);
  const Eigen::Vector3d all = runner.solver().force({"cylinder", "walls"});
  CHECK(systole::test::readCsvRows(dir + "/forces-all.csv").rows.at(1)[1] == all.x());

  // c = 2F/(ρ Ū² D) with Ū = 0.2, D = 0.1.
  const double drag = 2 * table.rows[1][1] / (0.04 * 0.1), lift = 2 * table.rows[1][2] / (0.04 * 0.1);
  std::printf("forces-cylinder.csv: cD %.8f (ref 5.57953523384), cL %.8f (ref 0.010618948146); "
              "step 1 to 2 changed cD by %.2e\n", drag, lift,
              std::abs(table.rows[1][1] / table.rows[0][1] - 1));
  CHECK(drag == Approx(5.57953523384).epsilon(0.01));
  CHECK(lift == Approx(0.010618948146).epsilon(0.01));
  std::filesystem::remove_all(dir);
}

TEST_CASE("output.forces: a coupled run writes one row per completed window") {
  const std::string dir = freshDir("forces-coupled");
  const FluidSceneSettings settings = test::readSettings(
      "  density: 1\n  viscosity: 0.01\n  time-step: 0.01\n"
      "  boundaries:\n"
      "    inlet: {type: velocity-inlet, peak: 0.3, time: {type: ramp, duration: 0.02}}\n"
      "    top: {type: wall}\n    bottom: {type: wall}\n    outlet: {type: traction-free}\n"
      "  interface: {group: top, write: force}\n"
      "  output: {dir: " + dir + ", every: 0, watch: {mid: [0.5, 0.2, 0]}, "
      "forces: {top: [top]}}\n");
  const FluidMesh mesh = test::channel2d(1.0, 0.4, 0.1);
  auto wallY = [](double t) { return 0.002 * std::sin(2 * M_PI * t / 0.08); };

  FluidRunner runner(settings, mesh);
  test::ScriptedCoupling coupling;
  coupling.wallY = wallY;
  runCoupled(coupling, runner, "Fluid-Wall");
  CHECK(coupling.initialized);
  CHECK(coupling.finalized);
  CHECK(coupling.triangleCalls == 0); // 2D: edges
  CHECK(coupling.edgeCalls == 1);
  CHECK(coupling.edges.size() % 2 == 0);
  CHECK(!coupling.edges.empty());
  CHECK(coupling.writtenName == "Force");

  // The reference: the converged steps only, each window's wall held over its two steps.
  FluidSceneSettings quiet = settings;
  quiet.forces.clear();
  quiet.watchPoints.clear();
  FluidRunner reference(quiet, mesh);
  std::vector<Eigen::Vector3d> expected;
  for (int w = 1; w <= 3; ++w) {
    std::vector<double> d(3 * reference.interfaceVertices().size(), 0.0);
    for (std::size_t k = 0; k < d.size() / 3; ++k) d[3 * k + 1] = wallY(0.02 * w);
    for (int s = 0; s < 2; ++s) {
      reference.setInterfaceDisplacement(d);
      reference.step(0.01);
    }
    expected.push_back(reference.solver().force({"top"}));
  }

  const auto rows = systole::test::readCsvRows(dir + "/forces-top.csv").rows;
  REQUIRE(rows.size() == 3);
  REQUIRE(systole::test::readCsvRows(dir + "/watch-mid.csv").rows.size() == 3);
  REQUIRE(coupling.windowData.size() == 3);
  for (int w = 0; w < 3; ++w) {
    INFO("window " << w + 1);
    const double scale = expected[w].norm();
    REQUIRE(scale > 0.0);
    CHECK(rows[w][0] == Approx(0.02 * (w + 1)).epsilon(1e-12));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const auto& force = coupling.windowData[w];
    for (std::size_t k = 0; k < force.size() / 3; ++k)
      sum += Eigen::Vector3d(force[3 * k], force[3 * k + 1], force[3 * k + 2]);
    for (int c = 0; c < 3; ++c) {
      CHECK(std::abs(rows[w][1 + c] - expected[w][c]) <= 1e-12 * scale);
      CHECK(std::abs(sum[c] - rows[w][1 + c]) <= 1e-12 * scale);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("output.forces: an unknown or non-wall group is named with its key") {
  auto make = [](const std::string& groups) {
    const FluidSceneSettings settings = test::readSettings(
        "  density: 1\n  viscosity: 0.01\n"
        "  boundaries:\n"
        "    inlet: {type: velocity-inlet, peak: 0.3}\n"
        "    top: {type: wall}\n    bottom: {type: wall}\n    outlet: {type: traction-free}\n"
        "  output:\n    dir: " + freshDir("forces-bad") + "\n    forces:\n      walls: " + groups +
        "\n");
    FluidRunner runner(settings, test::channel2d(1.0, 0.4, 0.2));
  };
  CHECK_THROWS_WITH(make("[top, botom]"),
                    "scene.yaml:13: settings.output.forces.walls: no boundary group 'botom' in "
                    "test mesh; the mesh has: bottom, inlet, outlet, top");
  CHECK_THROWS_WITH(make("[top, outlet]"),
                    Catch::StartsWith("scene.yaml:13: settings.output.forces.walls: group 'outlet' "
                                      "is not a wall"));
  CHECK_THROWS_AS(make("[top, outlet]"), systole::ConfigError);
  CHECK_THROWS_WITH(test::readSettings("  density: 1\n  viscosity: 1\n  boundaries: {top: "
                                       "{type: wall}}\n  output: {forces: {a: []}}\n"),
                    Catch::Contains("settings.output.forces.a: list the wall groups"));
}
