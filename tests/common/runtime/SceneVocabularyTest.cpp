// The keys every solver's settings share (common/runtime/SceneVocabulary.hpp): watch points in the
// scene's form, mesh paths from the scene file, linear-solver and interface blocks in their short
// and long forms, and one-line errors naming file, line and key.
#include "common/Error.hpp"
#include "common/runtime/SceneVocabulary.hpp"

#include <catch2/catch.hpp>

using namespace systole;

namespace {
yaml::Settings settingsOf(const std::string& body) {
  return yaml::Settings::loadString("settings:\n" + body, "dir/scene.yaml").child("settings");
}
std::string errorsOf(const yaml::Settings& s) {
  try {
    s.errors().throwIfAny();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST_CASE("watch points: the scene's {name, mesh, point}, 2 or 3 coordinates", "[common][runtime]") {
  const auto s = settingsOf("  watch:\n"
                            "    - {name: A, mesh: Solid-Flag, point: [0.6, 0.2, 0]}\n"
                            "    - {name: tip-2, point: [1, 2]}\n");
  const auto points = runtime::readWatchPoints(s.child("watch"), "Solid-Flag");
  CHECK(errorsOf(s).empty());
  REQUIRE(points.size() == 2);
  CHECK(points[0].name == "A");
  CHECK(points[0].point == std::array<double, 3>{0.6, 0.2, 0});
  CHECK(points[1].name == "tip-2");
  CHECK(points[1].point == std::array<double, 3>{1, 2, 0});
}

TEST_CASE("watch points: the older map form still reads", "[common][runtime]") {
  const auto s = settingsOf("  watch: {mid: [0.05, 0.005, 0], out: [0.1, 0, 0]}\n");
  const auto points = runtime::readWatchPoints(s.child("watch"), "Fluid-Wall");
  CHECK(errorsOf(s).empty());
  REQUIRE(points.size() == 2);
  CHECK(points[0].name == "mid");
  CHECK(points[1].point == std::array<double, 3>{0.1, 0, 0});
}

TEST_CASE("watch points: each mistake is one line naming file, line and key", "[common][runtime]") {
  const auto s = settingsOf("  watch:\n"
                            "    - {name: A, mesh: Fluid-Wall, point: [0.6, 0.2, 0]}\n"
                            "    - {name: A, point: [1]}\n"
                            "    - {name: 'a b', pont: [0, 0, 0]}\n");
  (void)runtime::readWatchPoints(s.child("watch"), "Solid-Flag");
  CHECK(errorsOf(s) ==
        "dir/scene.yaml:3: settings.watch[0].mesh: a solver watches its own mesh 'Solid-Flag'; name "
        "that or drop the key (the coupler's output.watch watches the other meshes)\n"
        "dir/scene.yaml:4: settings.watch[1].point: a watch point is [x, y, z] (or [x, y]: z = 0) [m]\n"
        "dir/scene.yaml:5: settings.watch[2]: missing required key 'point'\n"
        "dir/scene.yaml:5: settings.watch[2].pont: unknown key 'pont'; did you mean 'point'?\n"
        "dir/scene.yaml:2: settings.watch: watch point 'A' is given twice; names must be unique\n"
        "dir/scene.yaml:2: settings.watch: watch point names may use only letters, digits, '_' and "
        "'-' (they name the file watch-<name>.csv), got 'a b'");
}

TEST_CASE("mesh: a path or {file}, relative to the scene file", "[common][runtime]") {
  const auto path = settingsOf("  mesh: ../meshes/x.msh\n");
  CHECK(runtime::readMeshFile(path, "dir/scene.yaml").path == "meshes/x.msh");
  const auto block = settingsOf("  mesh: {file: /abs/x.geo, order: 2}\n");
  const runtime::MeshFile file = runtime::readMeshFile(block, "dir/scene.yaml");
  CHECK(file.path == "/abs/x.geo");
  CHECK(file.block.integer("order", 1) == 2);
  file.requireExisting();
  CHECK(errorsOf(block) == "dir/scene.yaml:2: settings.mesh.file: no file /abs/x.geo (a relative "
                           "path is taken from the scene file's directory)");
  const auto none = settingsOf("  density: 1\n");
  CHECK(runtime::readMeshFile(none, "dir/scene.yaml").path.empty());
  CHECK(errorsOf(none) == "dir/scene.yaml:1: settings: missing required key 'mesh'");
}

TEST_CASE("linear-solver: TYPE or {type, petsc-options, tolerance}", "[common][runtime]") {
  const std::vector<std::string> types{"direct", "ilu"};
  const auto absent = runtime::readLinearSolver(settingsOf("  x: 1\n").child("linear-solver"), types, "direct");
  CHECK_FALSE(absent.given);
  CHECK(absent.type == "direct");
  const auto shortForm = runtime::readLinearSolver(settingsOf("  linear-solver: ilu\n").child("linear-solver"),
                                                   types, "direct", 1e-10);
  CHECK(shortForm.given);
  CHECK(shortForm.type == "ilu");
  CHECK(shortForm.tolerance == 1e-10);
  CHECK_FALSE(shortForm.petscOptions);
  const auto s = settingsOf("  linear-solver: {type: ilu, petsc-options: '-ksp_monitor', tolerance: 1e-8}\n");
  const auto longForm = runtime::readLinearSolver(s.child("linear-solver"), types, "direct", 1e-10);
  CHECK(longForm.type == "ilu");
  CHECK(longForm.petscOptions == std::optional<std::string>("-ksp_monitor"));
  CHECK(longForm.tolerance == 1e-8);
  CHECK(errorsOf(s).empty());
  const auto bad = settingsOf("  linear-solver: {type: lu, tolerance: 1e-8}\n");
  (void)runtime::readLinearSolver(bad.child("linear-solver"), types, "direct");
  CHECK(errorsOf(bad) == "dir/scene.yaml:2: settings.linear-solver.type: 'lu' is not one of: direct, ilu; "
                         "did you mean 'ilu'?\n"
                         "dir/scene.yaml:2: settings.linear-solver.tolerance: unknown key 'tolerance' "
                         "(known keys here: type, petsc-options)");
}

TEST_CASE("interface: GROUP or {group, DATA-KEY}", "[common][runtime]") {
  const std::vector<std::string> data{"Pressure", "Force"};
  const auto shortForm = runtime::readInterface(settingsOf("  interface: flag\n").child("interface"),
                                                "read", data, "Pressure");
  CHECK(shortForm.group == "flag");
  CHECK(shortForm.data == "Pressure");
  CHECK_FALSE(shortForm.dataGiven);
  const auto longForm = runtime::readInterface(
      settingsOf("  interface: {group: flag, read: Force}\n").child("interface"), "read", data, "Pressure");
  CHECK(longForm.group == "flag");
  CHECK(longForm.data == "Force");
  CHECK(longForm.dataGiven);
  const auto bad = settingsOf("  interface: {read: Force}\n");
  CHECK(runtime::readInterface(bad.child("interface"), "read", data, "Pressure").group.empty());
  CHECK(errorsOf(bad) == "dir/scene.yaml:2: settings.interface: missing required key 'group'");
}

TEST_CASE("output: {dir, every, watch} with their defaults, every >= 0", "[common][runtime]") {
  const auto given = settingsOf("  output: {dir: out/x, every: 10, watch: [{name: A, point: [1, 2]}]}\n");
  const auto block = runtime::readOutput(given.child("output"), "out/default", "Solid");
  CHECK(errorsOf(given).empty());
  CHECK(block.dir == "out/x");
  CHECK(block.every == 10);
  REQUIRE(block.watch.size() == 1);
  CHECK(block.watch[0].point == std::array<double, 3>{1, 2, 0});

  const auto empty = settingsOf("  output: {}\n");
  const auto defaults = runtime::readOutput(empty.child("output"), "out/default", "Solid");
  CHECK(defaults.dir == "out/default");
  CHECK(defaults.every == 1);
  CHECK(defaults.watch.empty());

  const auto negative = settingsOf("  output: {every: -1}\n");
  runtime::readOutput(negative.child("output"), "out/default", "Solid");
  CHECK_THAT(errorsOf(negative), Catch::Contains("dir/scene.yaml:2") && Catch::Contains("every"));
}
