// The adapter's checks before any connection: call order, names, buffer sizes, bad values. Each
// error is one line that names the call and says what was expected.
#include "systole/Participant.hpp"
#include "systole/participant.h"
#include "common/Error.hpp"
#include "tests/adapters/support/FluidSolidScene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

using systole::Participant;
using systole::VertexID;

namespace {
std::string writeScene() { return systole::test::writeFluidSolidScene("test"); }
const std::vector<double> coords = {0, 0, 0, 1, 0, 0, 0, 1, 0};
} // namespace

TEST_CASE("participant names and meshes are checked against the scene", "[adapter]") {
  const auto scene = writeScene();
  CHECK_THROWS_WITH(Participant("Fuild", scene),
                    Catch::Contains("participant 'Fuild' is not in the scene") &&
                        Catch::Contains("Fluid, Solid"));
  CHECK_THROWS_AS(Participant("Fluid", scene + ".missing"), systole::ConfigError);
  Participant p("Fluid", scene);
  std::vector<VertexID> ids(3);
  CHECK_THROWS_WITH(p.setMeshVertices("Solid-Nodes", coords, ids),
                    Catch::Contains("has no mesh 'Solid-Nodes'") && Catch::Contains("Fluid-Nodes"));
  CHECK(p.getMeshDimensions("Fluid-Nodes") == 3);
  CHECK(p.getDataDimensions("Fluid-Nodes", "Force") == 3);
  CHECK_THROWS_WITH(p.getDataDimensions("Fluid-Nodes", "Pressure"),
                    Catch::Contains("does not write or read 'Pressure'"));
  // The scene gives Fluid 1 rank (participants.Fluid.ranks, default): rank 1 of 2 is refused.
  CHECK_THROWS_WITH(Participant("Fluid", scene, 1, 2),
                    Catch::Contains("gives it 1 rank(s) (participants.Fluid.ranks)"));
}

TEST_CASE("buffer sizes and values are checked with the expected size in the message", "[adapter]") {
  Participant p("Fluid", writeScene());
  std::vector<VertexID> ids(2);
  CHECK_THROWS_WITH(p.setMeshVertices("Fluid-Nodes", coords, ids),
                    Catch::Contains("got 9 coordinates for 2 ids, expected 6"));
  ids.resize(3);
  p.setMeshVertices("Fluid-Nodes", coords, ids);
  CHECK(ids == std::vector<VertexID>{0, 1, 2});
  CHECK(p.getMeshVertexSize("Fluid-Nodes") == 3);
  const std::vector<double> nan = {0, std::nan(""), 0};
  CHECK_THROWS_WITH(p.setMeshVertex("Fluid-Nodes", nan), Catch::Contains("is not finite"));
  CHECK_THROWS_WITH(p.setMeshTriangles("Fluid-Nodes", std::vector<VertexID>{0, 1}),
                    Catch::Contains("not a multiple of 3"));
  CHECK_THROWS_WITH(p.setMeshTriangles("Fluid-Nodes", std::vector<VertexID>{0, 1, 7}),
                    Catch::Contains("vertex id 7 is not on mesh 'Fluid-Nodes' (it has 3 vertices)"));
  CHECK_THROWS_WITH(p.writeData("Fluid-Nodes", "Force", ids, std::vector<double>(3, 1.0)),
                    Catch::Contains("got 3 values for 3 vertex ids, expected 9 (3 x 3)"));
  CHECK_THROWS_WITH(p.writeData("Fluid-Nodes", "Displacement", ids, std::vector<double>(9, 1.0)),
                    Catch::Contains("does not write 'Displacement'"));
  std::vector<double> force(9, 1.0);
  force[4] = INFINITY;
  CHECK_THROWS_WITH(p.writeData("Fluid-Nodes", "Force", ids, force),
                    Catch::Contains("non-finite value") && Catch::Contains("vertex 1"));
}

TEST_CASE("edges are checked like triangles: call order, pairs, ids on the mesh", "[adapter]") {
  Participant p("Fluid", writeScene());
  std::vector<VertexID> ids(3);
  CHECK_THROWS_WITH(p.setMeshEdge("Fluid-Nodes", 0, 1),
                    "setMeshEdge(): vertex id 0 is not on mesh 'Fluid-Nodes' (it has 0 vertices)");
  p.setMeshVertices("Fluid-Nodes", coords, ids);
  CHECK_NOTHROW(p.setMeshEdges("Fluid-Nodes", std::vector<VertexID>{0, 1, 1, 2}));
  CHECK_NOTHROW(p.setMeshEdge("Fluid-Nodes", 2, 0));
  CHECK_THROWS_WITH(p.setMeshEdges("Fluid-Nodes", std::vector<VertexID>{0, 1, 2}),
                    "setMeshEdges(Fluid-Nodes): 3 ids is not a multiple of 2 (2 ids per edge)");
  CHECK_THROWS_WITH(p.setMeshEdges("Fluid-Nodes", std::vector<VertexID>{0, 3}),
                    "setMeshEdges(): vertex id 3 is not on mesh 'Fluid-Nodes' (it has 3 vertices)");
  CHECK_THROWS_WITH(p.setMeshEdge("Fluid-Nodes", -1, 2),
                    "setMeshEdge(): vertex id -1 is not on mesh 'Fluid-Nodes' (it has 3 vertices)");
  CHECK_THROWS_WITH(p.setMeshEdge("Solid-Nodes", 0, 1),
                    Catch::Contains("setMeshEdge(): participant 'Fluid' has no mesh 'Solid-Nodes'"));
  p.finalize(); // never coupled: ends the definition phase without a coupler
  CHECK_THROWS_WITH(p.setMeshEdges("Fluid-Nodes", std::vector<VertexID>{0, 1}),
                    "setMeshEdges() called after finalize(); it is only valid before initialize()");
  CHECK_THROWS_WITH(p.setMeshEdge("Fluid-Nodes", 0, 1),
                    "setMeshEdge() called after finalize(); it is only valid before initialize()");

  systole_participant* c = systole_create("Fluid", writeScene().c_str(), 0, 1);
  REQUIRE(c);
  int cids[3];
  REQUIRE(systole_set_mesh_vertices(c, "Fluid-Nodes", 3, coords.data(), cids) == 0);
  const int pairs[] = {0, 1, 1, 2, 2, 7};
  CHECK(systole_set_mesh_edges(c, "Fluid-Nodes", 2, pairs) == 0);
  CHECK(std::string(systole_last_error(c)).empty());
  CHECK(systole_set_mesh_edges(c, "Fluid-Nodes", 3, pairs) == -1); // the third edge names vertex 7
  CHECK_THAT(systole_last_error(c), Catch::Equals("setMeshEdges(): vertex id 7 is not on mesh "
                                                  "'Fluid-Nodes' (it has 3 vertices)"));
  CHECK(systole_set_mesh_edges(c, "Fluid-Nodes", 0, pairs) == 0); // none: nothing to add
  systole_destroy(c);
}

TEST_CASE("call order is enforced with readable errors", "[adapter]") {
  Participant p("Solid", writeScene());
  std::vector<VertexID> ids(3);
  p.setMeshVertices("Solid-Nodes", coords, ids);
  CHECK(p.requiresInitialData()); // Displacement is marked initialize: true
  CHECK_FALSE(p.isCouplingOngoing());
  CHECK_THROWS_WITH(p.advance(0.1), Catch::Contains("advance() called before initialize()"));
  std::vector<double> values(9);
  CHECK_THROWS_WITH(p.readData("Solid-Nodes", "Force", ids, 0.0, values),
                    Catch::Contains("readData() called before initialize()"));
  CHECK_THROWS_WITH(p.getMaxTimeStepSize(), Catch::Contains("before initialize()"));
  // No coupler runs for this scene: initialize() gives up after connect-timeout, naming the file.
  ::unsetenv("SYSTOLE_COUPLER");
  CHECK_THROWS_WITH(p.initialize(), Catch::Contains("no coupler found") &&
                                        Catch::Contains(".systole/coupler"));
}

TEST_CASE("the C API reports failures through return codes and messages", "[adapter]") {
  const auto scene = writeScene();
  CHECK(systole_create("Nobody", scene.c_str(), 0, 1) == nullptr);
  CHECK_THAT(systole_last_error(nullptr), Catch::Contains("'Nobody' is not in the scene"));
  systole_participant* p = systole_create("Fluid", scene.c_str(), 0, 1);
  REQUIRE(p);
  int ids[3];
  CHECK(systole_set_mesh_vertices(p, "Fluid-Nodes", 3, coords.data(), ids) == 0);
  CHECK(ids[2] == 2);
  int dims = 0;
  CHECK(systole_get_data_dimensions(p, "Fluid-Nodes", "Force", &dims) == 0);
  CHECK(dims == 3);
  int writes = -1;
  CHECK(systole_writes_data(p, "Fluid-Nodes", "Force", &writes) == 0);
  CHECK(writes == 1);
  CHECK(systole_writes_data(p, "Fluid-Nodes", "Displacement", &writes) == 0); // read, not written
  CHECK(writes == 0);
  CHECK(systole_writes_data(p, "Solid-Nodes", "Force", &writes) == -1);
  CHECK(systole_advance(p, 0.1) == -1);
  CHECK_THAT(systole_last_error(p), Catch::Contains("before initialize()"));
  systole_destroy(p);
}

TEST_CASE("a converted pressure is read as Force, 3 values per vertex", "[adapter]") {
  const auto path = systole::test::writeAdapterScene("convert", "scene: adapter-convert\n"
                         "time: {window: 0.1, end: 1.0}\n"
                         "participants:\n"
                         "  Fluid: {solver: f, mesh: Fluid-Faces}\n"
                         "  Solid: {solver: s, mesh: Solid-Nodes}\n"
                         "coupling:\n"
                         "  scheme: serial-explicit\n"
                         "  order: [Fluid, Solid]\n"
                         "  exchange:\n"
                         "    - {data: Pressure, from: Fluid, to: Solid, convert: pressure-to-force,\n"
                         "       mapping: {method: nearest-neighbor, constraint: conservative}}\n"
                         "    - {data: Displacement, from: Solid, to: Fluid}\n");
  Participant fluid("Fluid", path), solid("Solid", path);
  CHECK(fluid.getDataDimensions("Fluid-Faces", "Pressure") == 1);
  CHECK(solid.getDataDimensions("Solid-Nodes", "Force") == 3);
  CHECK_THROWS_WITH(solid.getDataDimensions("Solid-Nodes", "Pressure"),
                    Catch::Contains("does not write or read 'Pressure'"));
}
