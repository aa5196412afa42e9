// Valid scenes: every field parsed, defaults, and the shipped default scene.
#include "common/Error.hpp"
#include "coupler/config/SceneLoader.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace systole::config;

namespace {

const char* const kFull = R"(scene: full
description: every key of the schema
effects: [inertia, convection, viscosity, wall-elasticity, large-rotation, remeshing]
time:
  window: 0.25
  end: 2.0
coupler:
  listen: tcp://0.0.0.0:4711
  connect-timeout: 5
  peer-timeout: 12.5
  heartbeat: 0.5
  max-frame-mib: 64
participants:
  Fluid:
    solver: systole-fluid
    model: tube-1d
    meshes: [Inner, Outer]
    args: [--verbose, "{participant}"]
    settings: {anything: {goes: [1, 2]}, not-checked: here}
  Solid_2:
    solver: /opt/bin/solid
    mesh: Wall
coupling:
  scheme: serial-implicit
  order: [Fluid, Solid_2]
  exchange:
    - {data: Force, from: Fluid/Outer, to: Solid_2}
    - data: Displacement
      from: Solid_2
      to: Fluid/Inner
      mapping: nearest-neighbor
      initialize: true
      dimension: 3
    - {data: Heat-Flux, from: Fluid/Inner, to: Solid_2, dimension: 1}
  convergence:
    - {data: Force, relative: 1.0e-4}
    - {data: Displacement, absolute: 1.0e-8}
  max-iterations: 50
  min-iterations: 2
  on-max-iterations: abort
  acceleration:
    method: constant
    relaxation: 0.3
    data: [Displacement]
output:
  dir: results/full
  every: 5
  watch:
    - {name: tip, mesh: Wall, point: [1, 2.5, -3]}
    - {name: probe-2, mesh: Inner, point: [0, 0, 0]}
)";

// Only what is required; everything else takes its default.
const char* const kMinimal = R"(scene: tube
time: {window: 0.1, end: 1.0}
participants:
  Fluid: {solver: systole-fluid, mesh: Fluid-Nodes}
  Solid: {solver: systole-solid, mesh: Solid-Nodes}
coupling:
  scheme: serial-explicit
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid}
    - {data: CrossSectionLength, from: Solid, to: Fluid}
)";

} // namespace

TEST_CASE("a full scene round-trips every field", "[scene]") {
  const Scene s = loadSceneFromString(kFull, "full.yaml");
  CHECK(s.file == "full.yaml");
  CHECK(s.name == "full");
  CHECK(s.description == "every key of the schema");
  CHECK(s.effects == std::vector<std::string>{"inertia", "convection", "viscosity",
                                              "wall-elasticity", "large-rotation", "remeshing"});
  CHECK(s.time.window == 0.25);
  CHECK(s.time.end == 2.0);
  CHECK(s.time.windows == 8);

  CHECK(s.coupler.listen == "tcp://0.0.0.0:4711");
  CHECK(s.coupler.connectTimeout == 5.0);
  CHECK(s.coupler.peerTimeout == 12.5);
  CHECK(s.coupler.heartbeat == 0.5);
  CHECK(s.coupler.maxFrameMiB == 64);

  CHECK(s.participantOrder == std::vector<std::string>{"Fluid", "Solid_2"});
  REQUIRE(s.findParticipant("Fluid"));
  const ParticipantSettings& fluid = *s.findParticipant("Fluid");
  CHECK(fluid.name == "Fluid");
  CHECK(fluid.solver == "systole-fluid");
  CHECK(fluid.model == "tube-1d");
  CHECK(fluid.meshes == std::vector<std::string>{"Inner", "Outer"});
  CHECK(fluid.args == std::vector<std::string>{"--verbose", "{participant}"});
  CHECK(fluid.line == 14);
  const ParticipantSettings& solid = *s.findParticipant("Solid_2");
  CHECK(solid.solver == "/opt/bin/solid");
  CHECK(solid.model.empty());
  CHECK(solid.meshes == std::vector<std::string>{"Wall"});
  CHECK(solid.args ==
        std::vector<std::string>{"--scene", "{scene}", "--participant", "{participant}"});
  CHECK(solid.line == 20);
  CHECK(s.findParticipant("Nobody") == nullptr);

  const CouplingSettings& c = s.coupling;
  CHECK(c.scheme == SchemeKind::SerialImplicit);
  CHECK(c.order == std::vector<std::string>{"Fluid", "Solid_2"});
  REQUIRE(c.exchanges.size() == 3);
  const ExchangeSettings& force = c.exchanges[0];
  CHECK(force.data == "Force");
  CHECK(force.dimension == 3);
  CHECK(force.from == "Fluid");
  CHECK(force.fromMesh == "Outer");
  CHECK(force.to == "Solid_2");
  CHECK(force.toMesh == "Wall");
  CHECK(force.mapping == MappingMethod::NearestNeighbor);
  CHECK_FALSE(force.initialize);
  CHECK(force.line == 27);
  const ExchangeSettings& displacement = c.exchanges[1];
  CHECK(displacement.data == "Displacement");
  CHECK(displacement.from == "Solid_2");
  CHECK(displacement.fromMesh == "Wall");
  CHECK(displacement.to == "Fluid");
  CHECK(displacement.toMesh == "Inner");
  CHECK(displacement.initialize);
  CHECK(displacement.line == 28);
  CHECK(c.exchanges[2].data == "Heat-Flux");
  CHECK(c.exchanges[2].dimension == 1);

  REQUIRE(c.convergence.size() == 2);
  CHECK(c.convergence[0].data == "Force");
  CHECK(c.convergence[0].kind == ConvergenceKind::Relative);
  CHECK(c.convergence[0].limit == 1.0e-4);
  CHECK(c.convergence[0].line == 36);
  CHECK(c.convergence[1].data == "Displacement");
  CHECK(c.convergence[1].kind == ConvergenceKind::Absolute);
  CHECK(c.convergence[1].limit == 1.0e-8);
  CHECK(c.maxIterations == 50);
  CHECK(c.minIterations == 2);
  CHECK(c.abortOnMaxIterations);
  CHECK(c.acceleration.method == AccelerationMethod::Constant);
  CHECK(c.acceleration.relaxation == 0.3);
  CHECK(c.acceleration.data == std::vector<std::string>{"Displacement"});

  CHECK(s.output.dir == "results/full");
  CHECK(s.output.every == 5);
  REQUIRE(s.output.watch.size() == 2);
  CHECK(s.output.watch[0].name == "tip");
  CHECK(s.output.watch[0].mesh == "Wall");
  CHECK(s.output.watch[0].point == std::vector<double>{1, 2.5, -3});
  CHECK(s.output.watch[1].name == "probe-2");
  CHECK(s.output.watch[1].mesh == "Inner");
}

TEST_CASE("a minimal scene takes the defaults", "[scene]") {
  const Scene s = loadSceneFromString(kMinimal, "min.yaml");
  CHECK(s.description.empty());
  CHECK(s.effects.empty());
  CHECK(s.time.windows == 10);
  CHECK(s.coupler.listen == "tcp://127.0.0.1:0");
  CHECK(s.coupler.connectTimeout == 30.0);
  CHECK(s.coupler.peerTimeout == 60.0);
  CHECK(s.coupler.heartbeat == 1.0);
  CHECK(s.coupler.maxFrameMiB == 256);
  CHECK(s.coupling.scheme == SchemeKind::SerialExplicit);
  CHECK(s.coupling.convergence.empty());
  CHECK(s.coupling.maxIterations == 100);
  CHECK(s.coupling.minIterations == 1);
  CHECK_FALSE(s.coupling.abortOnMaxIterations);
  CHECK(s.coupling.acceleration.method == AccelerationMethod::None);
  CHECK(s.coupling.acceleration.relaxation == 0.5);
  CHECK(s.coupling.acceleration.data.empty());
  REQUIRE(s.coupling.exchanges.size() == 2);
  CHECK(s.coupling.exchanges[0].dimension == 1);
  CHECK(s.coupling.exchanges[0].fromMesh == "Fluid-Nodes");
  CHECK(s.coupling.exchanges[0].toMesh == "Solid-Nodes");
  CHECK_FALSE(s.coupling.exchanges[1].initialize);
  CHECK(s.output.dir == "out/tube");
  CHECK(s.output.every == 1);
  CHECK(s.output.watch.empty());
}

TEST_CASE("the whole-number-of-windows check tolerates rounding", "[scene]") {
  // 0.1 * 3 != 0.3 in binary; the check is relative, not exact.
  std::string text = kMinimal;
  text.replace(text.find("{window: 0.1, end: 1.0}"), 23, "{window: 0.1, end: 0.3}");
  CHECK(loadSceneFromString(text, "t.yaml").time.windows == 3);
  text.replace(text.find("{window: 0.1, end: 0.3}"), 23, "{window: 0.5, end: 0.5}");
  CHECK(loadSceneFromString(text, "t.yaml").time.windows == 1);
}

TEST_CASE("the default scene configs/elastic-tube-1d.yaml loads", "[scene]") {
  const std::string path = std::string(SYSTOLE_SOURCE_DIR) + "/configs/elastic-tube-1d.yaml";
  const Scene s = loadScene(path);
  CHECK(s.file == path);
  CHECK(s.name == "elastic-tube-1d");
  CHECK(s.effects == std::vector<std::string>{"inertia", "wall-elasticity"});
  CHECK(s.time.window == 0.01);
  CHECK(s.time.end == 1.0);
  CHECK(s.time.windows == 100);
  CHECK(s.participantOrder == std::vector<std::string>{"Fluid", "Solid"});
  CHECK(s.participants.at("Fluid").solver == "systole-fluid");
  CHECK(s.participants.at("Fluid").model == "tube-1d");
  CHECK(s.participants.at("Fluid").meshes == std::vector<std::string>{"Fluid-Nodes"});
  CHECK(s.participants.at("Solid").solver == "systole-solid");
  CHECK(s.participants.at("Solid").model == "tube-wall-1d");
  CHECK(s.participants.at("Solid").meshes == std::vector<std::string>{"Solid-Nodes"});
  CHECK(s.coupling.scheme == SchemeKind::SerialImplicit);
  CHECK(s.coupling.order == std::vector<std::string>{"Fluid", "Solid"});
  REQUIRE(s.coupling.exchanges.size() == 2);
  CHECK(s.coupling.exchanges[0].data == "Pressure");
  CHECK(s.coupling.exchanges[0].from == "Fluid");
  CHECK(s.coupling.exchanges[0].to == "Solid");
  CHECK_FALSE(s.coupling.exchanges[0].initialize);
  CHECK(s.coupling.exchanges[1].data == "CrossSectionLength");
  CHECK(s.coupling.exchanges[1].from == "Solid");
  CHECK(s.coupling.exchanges[1].initialize);
  REQUIRE(s.coupling.convergence.size() == 2);
  for (const auto& c : s.coupling.convergence) {
    CHECK(c.kind == ConvergenceKind::Relative);
    CHECK(c.limit == 1e-5);
  }
  CHECK(s.coupling.maxIterations == 40);
  CHECK(s.coupling.acceleration.method == AccelerationMethod::IqnIls);
  CHECK(s.coupling.acceleration.initialRelaxation == 0.01);
  CHECK(s.coupling.acceleration.columns == 50);
  CHECK(s.coupling.acceleration.reuseWindows == 8);
  CHECK(s.coupling.acceleration.filter == QrFilter::Qr2);
  CHECK(s.coupling.acceleration.filterLimit == 1e-3);
  CHECK(s.coupling.acceleration.data == std::vector<std::string>{"CrossSectionLength"});
  CHECK(s.output.dir == "out/elastic-tube-1d");
  REQUIRE(s.output.watch.size() == 3);
  CHECK(s.output.watch[0].name == "inlet");
  CHECK(s.output.watch[1].point == std::vector<double>{5, 0, 0});
  CHECK(s.output.watch[2].name == "outlet");
  CHECK(s.output.watch[2].mesh == "Fluid-Nodes");
  CHECK(s.output.watch[2].point == std::vector<double>{10, 0, 0});
}

TEST_CASE("a missing scene file names the path", "[scene]") {
  CHECK_THROWS_WITH(loadScene("/nonexistent/x.yaml"),
                    "cannot read scene '/nonexistent/x.yaml': No such file or directory");
}
