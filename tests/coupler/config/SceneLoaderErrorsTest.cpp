// Invalid scenes: each kind of error, with its exact "file:line: key: message".
#include "common/Error.hpp"
#include "coupler/config/SceneLoader.hpp"

#include "tests/coupler/support/SceneErrors.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

using namespace systole::config;
using Catch::Matchers::StartsWith;

namespace {

// Line numbers below refer to this text; edits keep each line on its line.
const char* const kBase = R"(scene: tube
time:
  window: 0.1
  end: 1.0
participants:
  Fluid:
    solver: systole-fluid
    mesh: Fluid-Nodes
  Solid:
    solver: systole-solid
    mesh: Solid-Nodes
coupling:
  scheme: serial-implicit
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid}
    - {data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}
  convergence:
    - {data: Pressure, relative: 1.0e-5}
)";

// kBase with `from` replaced (it must occur exactly once), then `extra` appended (from line 20).
std::string edited(const std::string& from = "", const std::string& to = "",
                   const std::string& extra = "") {
  std::string text = kBase;
  if (!from.empty()) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    text.replace(at, from.size(), to);
  }
  return text + extra;
}

// kBase with several (from, to) replacements, applied in order, then `extra` appended.
std::string editedAll(const std::vector<std::pair<std::string, std::string>>& edits,
                      const std::string& extra = "") {
  std::string text = kBase;
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    text.replace(at, from.size(), to);
  }
  return text + extra;
}

// Every message of the ConfigError the text raises, one per line; fails when it loads.
std::vector<std::string> errorsOf(const std::string& text) {
  return systole::test::sceneErrors(text, "t.yaml");
}

// The only message; fails when there is not exactly one.
std::string errorOf(const std::string& text) { return systole::test::onlySceneError(text, "t.yaml"); }

} // namespace

TEST_CASE("the base scene of these tests is valid", "[scene][errors]") {
  CHECK_NOTHROW(loadSceneFromString(kBase, "t.yaml"));
}

TEST_CASE("unknown keys are reported with a suggestion", "[scene][errors]") {
  CHECK(errorOf(edited("", "", "ouput:\n  dir: x\n")) ==
        "t.yaml:20: ouput: unknown key 'ouput'; did you mean 'output'?");
  CHECK(errorOf(edited("", "", "frobnicate: 1\n")) ==
        "t.yaml:20: frobnicate: unknown key 'frobnicate' (known keys here: scene, description, "
        "effects, time, coupler, participants, coupling, output)");
  CHECK(errorsOf(edited("  convergence:", "  convergance:")) ==
        std::vector<std::string>{
            "t.yaml:12: coupling: missing required key 'convergence'",
            "t.yaml:18: coupling.convergance: unknown key 'convergance'; did you mean "
            "'convergence'?"});
  CHECK(errorOf(edited("", "", "coupler:\n  hartbeat: 2\n")) ==
        "t.yaml:21: coupler.hartbeat: unknown key 'hartbeat'; did you mean 'heartbeat'?");
  CHECK(errorOf(edited("{data: Pressure, from: Fluid, to: Solid}",
                       "{data: Pressure, from: Fluid, to: Solid, initialise: true}")) ==
        "t.yaml:16: coupling.exchange[0].initialise: unknown key 'initialise'; did you mean "
        "'initialize'?");
}

TEST_CASE("missing required keys", "[scene][errors]") {
  CHECK(errorsOf("description: nothing else\n") ==
        std::vector<std::string>{"t.yaml:1: missing required key 'scene'",
                                 "t.yaml:1: missing required key 'time'",
                                 "t.yaml:1: missing required key 'participants'",
                                 "t.yaml:1: missing required key 'coupling'"});
  CHECK(errorOf(edited("  end: 1.0\n", "")) == "t.yaml:2: time: missing required key 'end'");
  CHECK(errorOf(edited("    solver: systole-solid\n", "    model: x\n")) ==
        "t.yaml:9: participants.Solid: missing required key 'solver'");
  CHECK(errorOf(edited("    mesh: Solid-Nodes\n", "    model: x\n")) ==
        "t.yaml:9: participants.Solid: missing required key 'mesh' (or 'meshes' for several)");
  CHECK(errorOf(edited("from: Solid, to: Fluid,", "from: Solid,")) ==
        "t.yaml:17: coupling.exchange[1]: missing required key 'to'");
  CHECK(errorOf(edited("  scheme: serial-implicit", "  scheme:")) ==
        "t.yaml:13: coupling.scheme: required key has no value");
  CHECK(errorOf(edited("  Solid:\n    solver: systole-solid\n    mesh: Solid-Nodes\n",
                       "  Solid:\n\n\n")) ==
        "t.yaml:9: participants.Solid: has no settings; give at least solver and mesh");
}

TEST_CASE("wrong types", "[scene][errors]") {
  CHECK(errorOf(edited("window: 0.1", "window: abc")) ==
        "t.yaml:3: time.window: expected a number, got 'abc'");
  CHECK(errorOf(edited("order: [Fluid, Solid]", "order: Fluid")) ==
        "t.yaml:14: coupling.order: expected a list, got 'Fluid'");
  CHECK(errorOf(edited("initialize: true", "initialize: maybe")) ==
        "t.yaml:17: coupling.exchange[1].initialize: expected true or false, got 'maybe'");
  CHECK(errorOf(edited("time:\n  window: 0.1\n  end: 1.0\n", "time: 5\n\n\n")) ==
        "t.yaml:2: time: expected a mapping, got '5'");
  CHECK(errorOf(edited("", "", "coupler: {max-frame-mib: 1.5}\n")) ==
        "t.yaml:20: coupler.max-frame-mib: expected an integer, got '1.5'");
  CHECK(errorOf(edited("    mesh: Solid-Nodes", "    mesh: [Solid-Nodes]")) ==
        "t.yaml:11: participants.Solid.mesh: expected a string, got a list");
  CHECK(errorOf(edited("    mesh: Solid-Nodes", "    mesh: Solid-Nodes\n    settings: 3")) ==
        "t.yaml:12: participants.Solid.settings: expected a mapping (the solver's own settings)");
  CHECK(errorOf("- just\n- a list\n") ==
        "t.yaml:1: a scene must be a mapping with keys scene, time, participants and coupling");
  CHECK(errorOf("# only a comment\n") ==
        "t.yaml:1: the scene is empty; it needs keys scene, time, participants and coupling");
}

TEST_CASE("values out of range", "[scene][errors]") {
  CHECK(errorOf(edited("window: 0.1", "window: -1")) == "t.yaml:3: time.window: must be > 0, got -1");
  CHECK(errorOf(edited("", "", "coupler: {max-frame-mib: 5000}\n")) ==
        "t.yaml:20: coupler.max-frame-mib: must be between 1 and 4096, got 5000");
  CHECK(errorOf(edited("", "", "coupler: {connect-timeout: 0}\n")) ==
        "t.yaml:20: coupler.connect-timeout: must be > 0, got 0");
  CHECK(errorOf(edited("", "", "  max-iterations: 0\n")) ==
        "t.yaml:20: coupling.max-iterations: must be >= 1, got 0");
  CHECK(errorOf(edited("", "", "  max-iterations: 3\n  min-iterations: 4\n")) ==
        "t.yaml:21: coupling.min-iterations: must be <= coupling.max-iterations (3), got 4");
  CHECK(errorOf(edited("relative: 1.0e-5", "relative: -1.0e-5")) ==
        "t.yaml:19: coupling.convergence[0].relative: must be > 0, got -1.0e-5");
  CHECK(errorOf(edited("", "", "output: {every: 0}\n")) ==
        "t.yaml:20: output.every: must be >= 1, got 0");
  const std::string constant = "  acceleration: {method: constant, relaxation: ";
  CHECK(errorOf(edited("", "", constant + "0, data: [CrossSectionLength]}\n")) ==
        "t.yaml:20: coupling.acceleration.relaxation: must be > 0 and <= 1, got 0");
  CHECK(errorOf(edited("", "", constant + "1.5, data: [CrossSectionLength]}\n")) ==
        "t.yaml:20: coupling.acceleration.relaxation: must be > 0 and <= 1, got 1.5");
  CHECK_NOTHROW(loadSceneFromString(edited("", "", constant + "1, data: [CrossSectionLength]}\n"), "t"));
}

TEST_CASE("coupler addresses and timeouts", "[scene][errors]") {
  for (const char* bad : {"127.0.0.1:80", "tcp://127.0.0.1", "tcp://:80", "tcp://host:65536",
                          "tcp://host:http", "tcp://ho st:1", "tcp://[zz::1]:1", "unix:/tmp/x.sock"}) {
    CHECK(errorOf(edited("", "", std::string("coupler: {listen: '") + bad + "'}\n")) ==
          std::string("t.yaml:20: coupler.listen: expected tcp://HOST:PORT with PORT in 0..65535 "
                      "(e.g. tcp://127.0.0.1:0 for any free port), unix or mpi-port, got '") + bad + "'");
  }
  for (const char* good : {"tcp://localhost:65535", "tcp://[::1]:0", "tcp://10.0.0.2:7000", "unix", "mpi-port"}) {
    const Scene s =
        loadSceneFromString(edited("", "", std::string("coupler: {listen: '") + good + "'}\n"), "t");
    CHECK(s.coupler.listen == good);
  }
  CHECK(errorOf(edited("", "", "coupler:\n  peer-timeout: 10\n  heartbeat: 5\n")) ==
        "t.yaml:22: coupler.heartbeat: must be < coupler.peer-timeout / 2 (5), got 5");
  CHECK(errorOf(edited("", "", "coupler:\n  peer-timeout: 1.5\n")) ==
        "t.yaml:21: coupler.peer-timeout: must be > 2 * coupler.heartbeat (2), got 1.5");
}

TEST_CASE("bad choices list the allowed values", "[scene][errors]") {
  CHECK(errorOf(edited("scheme: serial-implicit", "scheme: serial-implict")) ==
        "t.yaml:13: coupling.scheme: 'serial-implict' is not one of: serial-explicit, "
        "serial-implicit, parallel-explicit, parallel-implicit; did you mean 'serial-implicit'?");
  CHECK(errorOf(edited("", "", "  on-max-iterations: stop\n")) ==
        "t.yaml:20: coupling.on-max-iterations: 'stop' is not one of: continue, abort");
  CHECK(errorOf(edited("to: Solid}", "to: Solid, mapping: nearest-neighbour}")) ==
        "t.yaml:16: coupling.exchange[0].mapping: 'nearest-neighbour' is not one of: "
        "nearest-neighbor, nearest-projection, rbf-global, rbf-pum; did you mean "
        "'nearest-neighbor'?");
  CHECK(errorsOf(edited("scene: tube", "scene: tube\neffects: [inertia, inerta, inertia]")) ==
        std::vector<std::string>{
            "t.yaml:2: effects[1]: 'inerta' is not one of: inertia, convection, viscosity, "
            "wall-elasticity, large-rotation, remeshing; did you mean 'inertia'?",
            "t.yaml:2: effects[2]: 'inertia' is listed twice"});
  CHECK(errorOf(edited("", "", "  acceleration: {method: aitkin}\n")) ==
        "t.yaml:20: coupling.acceleration.method: 'aitkin' is not one of: none, constant, aitken, "
        "iqn-ils, iqn-imvj; did you mean 'aitken'?");
}

TEST_CASE("YAML syntax errors name the line", "[scene][errors]") {
  try {
    loadSceneFromString(edited("    mesh: Solid-Nodes", "    mesh: Solid-Nodes\n   bad: indent"),
                        "t.yaml");
    FAIL("no exception");
  } catch (const systole::ConfigError& e) {
    CHECK_THAT(e.what(), StartsWith("t.yaml:12: invalid YAML: "));
  }
  try {
    loadSceneFromString(edited("scene: tube", "scene: [tube"), "t.yaml");
    FAIL("no exception");
  } catch (const systole::ConfigError& e) {
    CHECK_THAT(e.what(), StartsWith("t.yaml:2: invalid YAML: "));
  }
}

TEST_CASE("cross-references name what exists", "[scene][errors]") {
  CHECK(errorOf(edited("from: Fluid, to: Solid}", "from: Fuid, to: Solid}")) ==
        "t.yaml:16: coupling.exchange[0].from: participant 'Fuid' is not in participants (have: "
        "Fluid, Solid); did you mean 'Fluid'?");
  CHECK(errorOf(edited("to: Solid}", "to: Solid/Wall}")) ==
        "t.yaml:16: coupling.exchange[0].to: mesh 'Wall' is not in the meshes of participant "
        "'Solid' (have: Solid-Nodes)");
  CHECK(errorsOf(edited("    mesh: Fluid-Nodes", "    meshes: [A, B]")) ==
        std::vector<std::string>{
            "t.yaml:16: coupling.exchange[0].from: participant 'Fluid' has 2 meshes (A, B); name "
            "one as 'Fluid/<mesh>'",
            "t.yaml:17: coupling.exchange[1].to: participant 'Fluid' has 2 meshes (A, B); name "
            "one as 'Fluid/<mesh>'"});
  const Scene qualified = loadSceneFromString(
      editedAll({{"    mesh: Fluid-Nodes", "    meshes: [A, B]"},
                 {"from: Fluid,", "from: Fluid/B,"},
                 {"to: Fluid,", "to: Fluid/A,"}}),
      "t");
  CHECK(qualified.coupling.exchanges[0].fromMesh == "B");
  CHECK(qualified.coupling.exchanges[1].toMesh == "A");
  CHECK(errorOf(edited("order: [Fluid, Solid]", "order: [Fluid, Soild]")) ==
        "t.yaml:14: coupling.order[1]: participant 'Soild' is not in participants (have: Fluid, "
        "Solid); did you mean 'Solid'?");
  CHECK(errorOf(edited("{data: Pressure, relative", "{data: Presure, relative")) ==
        "t.yaml:19: coupling.convergence[0].data: data 'Presure' is not in coupling.exchange "
        "(have: Pressure, CrossSectionLength); did you mean 'Pressure'?");
  CHECK(errorOf(edited("", "", "  acceleration: {method: constant, data: [Area]}\n")) ==
        "t.yaml:20: coupling.acceleration.data[0]: data 'Area' is not in coupling.exchange "
        "(have: Pressure, CrossSectionLength)");
  CHECK(errorOf(edited("", "", "output:\n  watch:\n    - {name: a, mesh: Fluid-Node, point: "
                               "[0, 0, 0]}\n")) ==
        "t.yaml:22: output.watch[0].mesh: mesh 'Fluid-Node' is not in the scene's meshes (have: "
        "Fluid-Nodes, Solid-Nodes); did you mean 'Fluid-Nodes'?");
  CHECK(errorOf(edited("    mesh: Solid-Nodes", "    mesh: Fluid-Nodes")) ==
        "t.yaml:11: participants.Solid.mesh: mesh 'Fluid-Nodes' is already provided by "
        "participant 'Fluid' (line 8); mesh names must be unique in a scene");
}

TEST_CASE("participants and order", "[scene][errors]") {
  CHECK(errorOf(edited("order: [Fluid, Solid]", "order: [Fluid]")) ==
        "t.yaml:14: coupling.order: must list exactly 2 participants (the first one runs first "
        "in each window), got 1");
  CHECK(errorOf(edited("order: [Fluid, Solid]", "order: [Fluid, Fluid]")) ==
        "t.yaml:14: coupling.order[1]: participant 'Fluid' is listed twice");
  CHECK(errorOf(edited("  Solid:", "  Rigid: {solver: r, mesh: R}\n  Solid:")) ==
        "t.yaml:15: coupling.order: participant 'Rigid' is missing; the serial schemes couple "
        "exactly 2 participants, so order must name all of them");
  CHECK(errorOf(editedAll({{"  Fluid:", "  Flu.id:"},
                           {"[Fluid, Solid]", "[Flu.id, Solid]"},
                           {"from: Fluid,", "from: Flu.id,"},
                           {"to: Fluid,", "to: Flu.id,"}})) ==
        "t.yaml:6: participants.Flu.id: participant names may use only letters, digits, '_' and "
        "'-' (they appear in file names and in 'Participant/Mesh'), got 'Flu.id'");
  const std::string alone = "scene: s\ntime: {window: 1, end: 1}\nparticipants:\n"
                            "  Fluid: {solver: f, mesh: M}\ncoupling:\n  scheme: serial-explicit\n"
                            "  order: [Fluid]\n  exchange: []\n";
  CHECK(errorsOf(alone) == std::vector<std::string>{
                               "t.yaml:3: participants: a scene couples at least 2 participants, "
                               "got 1",
                               "t.yaml:7: coupling.order: must list exactly 2 participants (the "
                               "first one runs first in each window), got 1",
                               "t.yaml:8: coupling.exchange: must list at least one exchange"});
  CHECK(errorOf(edited("    mesh: Solid-Nodes", "    mesh: S\n    meshes: [T]")) ==
        "t.yaml:12: participants.Solid.meshes: give either mesh: (one mesh) or meshes: (a list), "
        "not both");
}

TEST_CASE("exchanged data", "[scene][errors]") {
  CHECK(errorOf(edited("{data: Pressure, from: Fluid, to: Solid}",
                       "{data: Pressure, from: Fluid, to: Fluid}")) ==
        "t.yaml:16: coupling.exchange[0].to: is the same participant as from ('Fluid'); data is "
        "exchanged between two different participants");
  CHECK(errorOf(editedAll({{"{data: Pressure, from: Fluid, to: Solid}",
                            "{data: Pressure, from: Solid, to: Fluid}"},
                           {"data: CrossSectionLength, from: Solid", "data: Pressure, from: Solid"}})) ==
        "t.yaml:17: coupling.exchange[1]: 'Pressure' is already sent to 'Fluid' by the exchange "
        "at line 16; a participant receives each data once");
  CHECK(errorOf(edited("to: Solid}", "to: Solid, dimension: 3}")) ==
        "t.yaml:16: coupling.exchange[0].dimension: 'Pressure' has dimension 1, got 3; drop "
        "dimension: or use another data name");
  CHECK(errorOf(editedAll({{"{data: Pressure, from", "{data: Pressur, from"},
                           {"{data: Pressure, rel", "{data: Pressur, rel"}})) ==
        "t.yaml:16: coupling.exchange[0].data: unknown data 'Pressur': give its dimension: (1 or "
        "3), or use a known name (CrossSectionLength, Displacement, DisplacementDelta, Force, "
        "Pressure, Temperature, Traction, Velocity); did you mean 'Pressure'?");
  CHECK(errorOf(edited("{data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}",
                       "{data: Area, from: Solid, to: Fluid, dimension: 2}")) ==
        "t.yaml:17: coupling.exchange[1].dimension: '2' is not one of: 1, 3");
}

TEST_CASE("scheme-dependent keys", "[scene][errors]") {
  CHECK(errorOf(edited("scheme: serial-implicit", "scheme: serial-explicit")) ==
        "t.yaml:18: coupling.convergence: applies only to implicit schemes (an explicit "
        "scheme does not iterate); remove it or change the scheme");
  const std::string explicitOnly =
      editedAll({{"scheme: serial-implicit", "scheme: serial-explicit"},
                 {"  convergence:\n    - {data: Pressure, relative: 1.0e-5}\n", ""}});
  CHECK_NOTHROW(loadSceneFromString(explicitOnly, "t"));
  CHECK(errorOf(explicitOnly + "  acceleration: {method: none}\n") ==
        "t.yaml:18: coupling.acceleration: applies only to implicit schemes (an explicit "
        "scheme does not iterate); remove it or change the scheme");
  CHECK(errorOf(edited("  convergence:\n    - {data: Pressure, relative: 1.0e-5}\n", "")) ==
        "t.yaml:12: coupling: missing required key 'convergence'");
  CHECK(errorOf(edited("relative: 1.0e-5}", "relative: 1.0e-5, absolute: 1}")) ==
        "t.yaml:19: coupling.convergence[0].absolute: give one of relative:, absolute: or "
        "residual-relative: per entry (use several entries for several criteria)");
  CHECK(errorOf(edited("{data: Pressure, relative: 1.0e-5}", "{data: Pressure}")) ==
        "t.yaml:19: coupling.convergence[0]: missing required key 'relative' (or 'absolute', "
        "'residual-relative')");
  CHECK(errorOf(edited("", "", "  acceleration: {method: constant}\n")) ==
        "t.yaml:20: coupling.acceleration: missing required key 'data' (the data to accelerate, "
        "e.g. [CrossSectionLength])");
  CHECK(errorOf(edited("", "", "  acceleration: {relaxation: 0.2}\n")) ==
        "t.yaml:20: coupling.acceleration.relaxation: applies only to method: constant");
  CHECK(errorOf(edited("", "", "  acceleration: {method: constant, data: [Pressure]}\n")) ==
        "t.yaml:20: coupling.acceleration.data[0]: 'Pressure' is written by Fluid, the first "
        "participant of the serial scheme; relax data written by Solid instead");
}

TEST_CASE("end must be a whole number of windows", "[scene][errors]") {
  CHECK(errorOf(edited("end: 1.0", "end: 1.05")) ==
        "t.yaml:4: time.end: must be a whole number of time windows (end / window = 10.5); use "
        "e.g. end: 1 or 1.1");
  CHECK(errorOf(edited("end: 1.0", "end: 0.05")) == "t.yaml:4: time.end: must be >= time.window "
                                                   "(0.1), got 0.05");
}

TEST_CASE("output watch points", "[scene][errors]") {
  CHECK(errorsOf(edited("", "", "output:\n  watch:\n"
                                "    - {name: a, mesh: Fluid-Nodes, point: [0, 0]}\n"
                                "    - {name: a, mesh: Fluid-Nodes, point: [0, 0, x]}\n"
                                "    - {name: a/b, mesh: Fluid-Nodes, point: [0, 0, 0]}\n")) ==
        std::vector<std::string>{
            "t.yaml:22: output.watch[0].point: must have exactly 3 coordinates [x, y, z], got 2",
            "t.yaml:23: output.watch[1].name: watch point 'a' is already defined at line 22",
            "t.yaml:23: output.watch[1].point[2]: expected a number, got 'x'",
            "t.yaml:24: output.watch[2].name: watch point names may use only letters, digits, "
            "'_' and '-' (they name the file watch-<name>.csv), got 'a/b'"});
}

TEST_CASE("all errors are reported at once, in line order", "[scene][errors]") {
  const std::string text = editedAll({{"window: 0.1", "window: zero"},
                                      {"serial-implicit", "implicit"},
                                      {"from: Fluid, to: Solid", "from: FluidX, to: Solid"}},
                                     "extra: 1\n");
  CHECK(errorsOf(text) ==
        std::vector<std::string>{
            "t.yaml:3: time.window: expected a number, got 'zero'",
            "t.yaml:13: coupling.scheme: 'implicit' is not one of: serial-explicit, "
            "serial-implicit, parallel-explicit, parallel-implicit",
            "t.yaml:16: coupling.exchange[0].from: participant 'FluidX' is not in participants "
            "(have: Fluid, Solid); did you mean 'Fluid'?",
            "t.yaml:20: extra: unknown key 'extra' (known keys here: scene, description, effects, "
            "time, coupler, participants, coupling, output)"});
}
