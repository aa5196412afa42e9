// The solvers' common runtime (common/runtime/) as the executables show it: one command line
// (usage errors exit 2 in every solver), --check making the run's checks, $SYSTOLE_OUTPUT_DIR
// honoured by the fluid and the solid as by the rigid solver, and watch points in the scene's
// {name, mesh, point} form in every solver that has them.
#include "tests/integration/support/Processes.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace systole::test;

namespace {

std::string write(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/scene.yaml";
  std::ofstream(path) << text;
  return path;
}

// A navier-stokes channel standalone for one step; `settings` replaces the output and interface.
std::string fluidScene(const std::string& dir, const std::string& settings) {
  std::ostringstream s;
  s << "scene: runtime-fluid\ntime: {window: 0.005, end: 0.005}\noutput: {dir: out/runtime-fluid}\n"
    << "participants:\n  Fluid:\n    solver: systole-fluid\n    model: navier-stokes\n"
    << "    mesh: Fluid-Wall\n    settings:\n"
    << "      mesh: " << source("meshes/fluid/channel.geo") << "\n"
    << "      density: 1060\n      viscosity: 0.0035\n      time-step: 0.005\n"
    << "      linear-solver: {type: direct}\n"
    << "      boundaries:\n"
    << "        inlet: {type: velocity-inlet, peak: 0.3}\n        outlet: {type: traction-free}\n"
    << "        top: {type: wall}\n        bottom: {type: wall}\n"
    << settings;
  return write(dir, s.str());
}

// The CSM bar standalone (static, order 1); `settings` adds output and interface keys.
std::string solidScene(const std::string& dir, const std::string& settings) {
  std::ostringstream s;
  s << "scene: runtime-solid\n"
    << "participants:\n  Solid:\n    solver: systole-solid\n    model: solid-fe\n"
    << "    mesh: Solid-Interface\n    settings:\n"
    << "      mesh: {file: " << source("meshes/solid/turek-hron-csm.geo") << ", order: 1}\n"
    << "      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}\n"
    << "      boundary: [{group: clamp, type: fixed}]\n"
    << "      loads: {gravity: [0, -2]}\n"
    << "      linear-solver: cholmod\n"
    << settings;
  return write(dir, s.str());
}

} // namespace

TEST_CASE("solver runtime: a bad command line exits 2 with the usage in every solver",
          "[integration][runtime]") {
  for (const std::string solver : {"systole-fluid", "systole-solid", "systole-rigid"}) {
    INFO(solver);
    const auto bogus = runToEnd(bin(solver), {"--bogus"}, {}, 20);
    CHECK(bogus.status == systole::launcher::ExitStatus::exited(2));
    CHECK_THAT(bogus.err, Catch::Contains("usage: " + solver + " --scene FILE --participant NAME"));
    const auto twice = runToEnd(bin(solver), {"--scene", "a.yaml", "--standalone", "b.yaml"}, {}, 20);
    CHECK(twice.status == systole::launcher::ExitStatus::exited(2));
    CHECK_THAT(twice.err, Catch::Contains("give one of --scene or --standalone, once"));
  }
}

TEST_CASE("solver runtime: --check refuses what the coupled run would refuse", "[integration][runtime]") {
  const std::string dir = freshDir("runtime-check");
  // The fluid without its interface group, with a watch point on another participant's mesh.
  const std::string fluid = fluidScene(
      dir, "      output: {dir: out/runtime-fluid/fluid, watch: [{name: mid, mesh: Solid, point: [0.05, 0.005, 0]}]}\n");
  const auto f = runToEnd(bin("systole-fluid"), {"--scene", fluid, "--participant", "Fluid", "--check"}, {}, 30);
  CHECK(f.status == systole::launcher::ExitStatus::exited(2));
  CHECK_THAT(f.err, Catch::Contains("participants.Fluid.settings: a coupled navier-stokes participant needs "
                                    "interface: {group: NAME}"));
  CHECK_THAT(f.err, Catch::Contains("participants.Fluid.settings.output.watch[0].mesh: a solver watches its "
                                    "own mesh 'Fluid-Wall'"));
  // The rigid bodies without a surface to couple on.
  const std::string rigid = write(dir, "scene: r\ntime: {window: 0.01, end: 0.02}\nparticipants:\n  Plate:\n"
                                       "    solver: systole-rigid\n    model: rigid-6dof\n    mesh: Plate-Mesh\n"
                                       "    settings:\n      bodies: [{name: p, mass: 1, inertia: [1, 1, 1]}]\n");
  const auto r = runToEnd(bin("systole-rigid"), {"--scene", rigid, "--participant", "Plate", "--check"}, {}, 30);
  CHECK(r.status == systole::launcher::ExitStatus::exited(2));
  CHECK_THAT(r.err, Catch::Contains("participants.Plate.settings.bodies: no body has a shape"));
  CHECK(runToEnd(bin("systole-rigid"), {"--standalone", rigid, "--check"}, {}, 30).status.success());
  // The solid with a watch point on a mesh not its own.
  const std::string solid = solidScene(dir, "      output: {watch: [{name: A, mesh: Fluid-Wall, point: [0.6, 0.2]}]}\n");
  const auto s = runToEnd(bin("systole-solid"), {"--standalone", solid, "--check"}, {}, 30);
  CHECK(s.status == systole::launcher::ExitStatus::exited(2));
  CHECK_THAT(s.err, Catch::Contains("participants.Solid.settings.output.watch[0].mesh: a solver watches its "
                                    "own mesh 'Solid-Interface'"));
}

TEST_CASE("solver runtime: $SYSTOLE_OUTPUT_DIR moves the fluid's and the solid's output, watch points "
          "in the scene's form", "[integration][runtime]") {
  const std::string dir = freshDir("runtime-output");
  const std::string out = freshDir("runtime-output-moved");
  const std::string fluid = fluidScene(
      dir, "      wall-motion: {group: top, amplitude: 1.0e-5, period: 0.04}\n"
           "      output: {dir: out/runtime-fluid/fluid, every: 0, watch: [{name: mid, mesh: Fluid-Wall, "
           "point: [0.05, 0.005, 0]}]}\n");
  const auto f = runToEnd(bin("systole-fluid"), {"--standalone", fluid}, {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  INFO(f.err);
  REQUIRE(f.status.success());
  CHECK(std::filesystem::is_regular_file(out + "/fluid/watch-mid.csv"));

  const std::string solid = solidScene(
      dir, "      output: {dir: out/runtime-solid, every: 0, watch: [{name: A, mesh: Solid-Interface, "
           "point: [0.6, 0.2]}]}\n");
  const auto s = runToEnd(bin("systole-solid"), {"--standalone", solid}, {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  INFO(s.err);
  REQUIRE(s.status.success());
  CHECK(std::filesystem::is_regular_file(out + "/watch-A.csv"));
  // --output wins over both.
  const std::string mine = freshDir("runtime-output-given");
  const auto given = runToEnd(bin("systole-solid"), {"--standalone", solid, "--output", mine},
                              {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  REQUIRE(given.status.success());
  CHECK(std::filesystem::is_regular_file(mine + "/watch-A.csv"));
}
