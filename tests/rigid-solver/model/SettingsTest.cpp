// The rigid-6dof settings: the demo config loads, and every rule of the schema reports with
// file:line and a fix.
#include "rigid-solver/model/RigidSettings.hpp"

#include <catch2/catch.hpp>

using namespace systole::rigid;

namespace {

// A scene around one body entry (indented under `bodies:`), plus optional top-level settings.
std::string scene(const std::string& body, const std::string& extra = "") {
  return "scene: s\ntime: {window: 0.01, end: 0.1}\nparticipants:\n  R:\n    solver: systole-rigid\n"
         "    model: rigid-6dof\n    mesh: R-Surface\n    settings:\n" + extra +
         "      bodies:\n        - name: b\n          mass: 1\n          inertia: [1, 1, 1]\n" + body;
}

RigidSettings load(const std::string& text) {
  return RigidSettings::fromScene(systole::yaml::Settings::loadString(text, "scene.yaml"), "R");
}

std::string problems(const std::string& text) {
  try {
    load(text);
  } catch (const systole::ConfigError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("settings: configs/rigid-hinged-plate.yaml loads as documented", "[rigid][settings]") {
  const auto s = RigidSettings::fromScene(std::string(SYSTOLE_SOURCE_DIR) + "/configs/rigid-hinged-plate.yaml", "Leaflet");
  REQUIRE(s.model.bodies.size() == 1);
  const BodyDefinition& b = s.model.bodies.front();
  CHECK(b.name == "leaflet");
  CHECK(b.mass == 2.4e-4);
  CHECK(b.joint.type == JointType::Hinge);
  CHECK(b.stops.max == 1.4835);
  CHECK(b.moment.at(0.1).z() == Approx(1.0e-4).epsilon(1e-12));
  CHECK(b.moment.at(0.26).z() == Approx(0.0).margin(1e-12));
  REQUIRE(b.shape);
  CHECK(b.shape->cells[2] == 20);
  CHECK(s.model.gravity.y() == -9.81);
}

TEST_CASE("settings: a minimal body takes the defaults", "[rigid][settings]") {
  const auto s = load(scene(""));
  const BodyDefinition& b = s.model.bodies.front();
  CHECK(b.joint.type == JointType::Free);
  CHECK(b.inertia == Matrix3::Identity());
  CHECK(s.model.coupledLoad == CoupledLoad::Pressure);
  CHECK(s.outputEvery == 1);
  CHECK(!b.shape);
  CHECK(b.stops.max == std::numeric_limits<double>::infinity());
}

TEST_CASE("settings: six inertia components, tables and fixed rotations", "[rigid][settings]") {
  const auto s = load(scene("          fixed: [x, rx, ry]\n"
                            "          loads: {force: {times: [0, 1], values: [[0, 0, 0], [2, 4, 6]]}}\n"
                            "          torsion-spring: {stiffness: 3}\n",
                            "      load-data: Traction\n"));
  const BodyDefinition& b = s.model.bodies.front();
  CHECK(bodyGeometry(b).rotation == RotationKind::Axis);
  CHECK(bodyGeometry(b).axis == Vector3::UnitZ());
  CHECK(bodyGeometry(b).fixedTranslation == std::array<bool, 3>{true, false, false});
  CHECK(b.force.at(0.5) == Vector3(1, 2, 3));
  CHECK(s.model.coupledLoad == CoupledLoad::Traction);
  const auto full = load(scene("").replace(scene("").find("[1, 1, 1]"), 9, "[2, 3, 4, 0.1, 0.2, 0.3]"));
  CHECK(full.model.bodies.front().inertia(0, 1) == 0.1);
  CHECK(full.model.bodies.front().inertia(1, 2) == 0.2);
  CHECK(full.model.bodies.front().inertia(0, 2) == 0.3);
}

TEST_CASE("settings: mistakes are reported with file:line, key and a fix", "[rigid][settings]") {
  struct Case {
    std::string body, expected;
  };
  const std::vector<Case> cases = {
      {"          dampnig: 1\n", "scene.yaml:13: participants.R.settings.bodies[0].dampnig: unknown key"},
      {"          joint: {type: hinge, point: [0, 0, 0]}\n", "missing required key 'axis'"},
      {"          joint: {type: hnge}\n", "did you mean 'hinge'?"},
      {"          fixed: [rx]\n", "fixes one rotation only"},
      {"          torsion-spring: {stiffness: 1}\n", "applies to hinges only"},
      {"          joint: {type: pivot, point: [0, 0, 0]}\n          spring: {stiffness: [1, 1, 1]}\n",
       "applies to free bodies only"},
      {"          joint: {type: hinge, point: [0, 0, 0], axis: [0, 0, 1]}\n"
       "          initial: {rotation: [0.1, 0, 0]}\n",
       "must be parallel to the hinge axis"},
      {"          joint: {type: hinge, point: [0, 0, 0], axis: [0, 0, 1]}\n"
       "          stops: {min: 0.5, max: 0.2}\n",
       "min must be below max"},
      {"          joint: {type: hinge, point: [0, 0, 0], axis: [0, 0, 1]}\n"
       "          stops: {max: 0.2, restitution: 1}\n",
       "must be < 1"},
      {"          joint: {type: hinge, point: [0, 0, 0], axis: [0, 0, 1]}\n"
       "          stops: {min: 0.5}\n",
       "stops: the initial hinge angle 0 rad is outside the stops [0.5, inf]"},
      {"          loads: {moment: {times: [0, 0], values: [[0, 0, 0], [1, 1, 1]]}}\n",
       "strictly increasing"},
      {"          loads: {force: [1, 2]}\n", "expected 3 numbers"},
      {"          shape: {type: box, size: [1, 0, 1]}\n", "must be > 0"},
      {"          shape: {type: msh, size: [1, 1, 1]}\n", "'msh' is not one of: box"},
      {"          fixed: [x]\n          initial: {velocity: [1, 0, 0]}\n", "along a fixed axis"},
  };
  for (const auto& c : cases) {
    const std::string text = problems(scene(c.body));
    INFO(c.body << " -> " << text);
    CHECK_THAT(text, Catch::Contains(c.expected));
  }
  CHECK_THAT(problems(scene("").replace(scene("").find("mass: 1"), 7, "mass: 0")), Catch::Contains("mass: must be > 0"));
  CHECK_THAT(problems(scene("").replace(scene("").find("[1, 1, 1]"), 9, "[1, 1, 3]")),
             Catch::Contains("the largest must not exceed the sum"));
  CHECK_THAT(problems(scene("        - name: b\n          mass: 1\n          inertia: [1, 1, 1]\n")),
             Catch::Contains("defined twice"));
  CHECK_THAT(problems(scene("").replace(scene("").find("rigid-6dof"), 10, "tube-1d")),
             Catch::Contains("is not provided by systole-rigid"));
  // Several problems come together, one per line.
  const std::string many = problems(scene("          fixed: [rx]\n          joint: {type: hnge}\n"));
  CHECK(std::count(many.begin(), many.end(), '\n') >= 1);
}
