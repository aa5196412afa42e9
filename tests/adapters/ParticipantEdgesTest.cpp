// Edges travel from the adapter to the coupler: a participant on 2 ranks (two Participant objects
// over TCP, one thread each; no MPI needed) registers its polyline in two parts, and the
// coupler's ParticipantHub joins them with each rank's vertex offset, as it joins triangles. And
// a whole coupler run on such 2D interfaces stops before its first window when they do not meet.
#include "systole/Participant.hpp"
#include "common/protocol/Messages.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/SocketChannel.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "coupler/daemon/Coupler.hpp"
#include "coupler/daemon/ParticipantHub.hpp"
#include "tests/support/LoopbackHub.hpp"
#include "tests/adapters/support/FluidSolidScene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace systole;

namespace {

std::string writeScene() {
  return test::writeAdapterScene("edges", "scene: adapter-edges\n"
                         "time: {window: 0.1, end: 1.0}\n"
                         "coupler: {connect-timeout: 20}\n"
                         "participants:\n"
                         "  Fluid: {solver: f, mesh: Fluid-Flag, ranks: 2}\n"
                         "  Solid: {solver: s, mesh: Solid-Flag}\n"
                         "coupling:\n"
                         "  scheme: serial-explicit\n"
                         "  order: [Fluid, Solid]\n"
                         "  exchange:\n"
                         "    - {data: Pressure, from: Fluid, to: Solid, mapping: nearest-projection}\n"
                         "    - {data: Displacement, from: Solid, to: Fluid}\n");
}

// The points x = first .. first + count - 1 on the x axis and the edges joining them in order,
// numbered from 0 as every rank numbers its own vertices.
void registerLine(Participant& p, const std::string& mesh, int first, int count) {
  std::vector<double> coordinates;
  for (int i = first; i < first + count; ++i) coordinates.insert(coordinates.end(), {double(i), 0, 0});
  std::vector<VertexID> ids(count);
  p.setMeshVertices(mesh, coordinates, ids);
  std::vector<VertexID> edges;
  for (int i = 0; i + 1 < count; ++i) edges.insert(edges.end(), {ids[i], ids[i + 1]});
  p.setMeshEdges(mesh, edges);
}

// Runs a participant to its end in a thread; the error it threw, if any, lands in `error`.
std::thread participant(std::function<void()> body, std::string& error) {
  return std::thread([body = std::move(body), &error] {
    try {
      body();
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
}

} // namespace

TEST_CASE("the coupler joins the edges of 2 ranks with each rank's vertex offset", "[adapter][edges]") {
  const std::string path = writeScene();
  const config::Scene scene = config::loadScene(path);
  test::LoopbackHub coupler(scene, "edges-token");
  daemon::ParticipantHub& hub = coupler.hub;

  std::string errors[3];
  const auto run = [&](const char* name, int rank, int size, int first, int count) {
    return [=] {
      Participant p(name, path, rank, size);
      registerLine(p, std::string(name) + "-Flag", first, count);
      if (std::string(name) == "Solid") p.setMeshEdge("Solid-Flag", 2, 0); // a third, backwards
      p.initialize();
      // Catch's assertions are for the test's thread only: report through the error string.
      if (p.isCouplingOngoing()) throw std::runtime_error("the first Step did not finish the run");
      p.finalize();
    };
  };
  std::thread threads[] = {participant(run("Fluid", 0, 2, 0, 4), errors[0]),
                           participant(run("Fluid", 1, 2, 4, 5), errors[1]),
                           participant(run("Solid", 0, 1, 0, 3), errors[2])};
  try {
    hub.gather(20.0);
    const mesh::Mesh& fluid = hub.mesh("Fluid-Flag");
    CHECK(fluid.vertexCount() == 9);
    // Rank 0: 0-1 1-2 2-3; rank 1 numbered its vertices 0..4, which follow rank 0's 4 vertices.
    CHECK(fluid.edges == std::vector<std::int32_t>{0, 1, 1, 2, 2, 3, 4, 5, 5, 6, 6, 7, 7, 8});
    CHECK(fluid.triangles.empty());
    CHECK(hub.mesh("Solid-Flag").edges == std::vector<std::int32_t>{0, 1, 1, 2, 2, 0});
    protocol::Step finish;
    finish.action = protocol::StepAction::Finish;
    hub.sendStep("Fluid", finish);
    hub.sendStep("Solid", finish);
    hub.finish(20.0);
  } catch (const std::exception& e) {
    hub.abortAll(e.what());
    for (auto& t : threads) t.join();
    FAIL(e.what());
  }
  for (auto& t : threads) t.join();
  for (const auto& e : errors) CHECK(e.empty());
}

namespace {

// Fluid and Solid, one window of serial-explicit coupling, nearest projection both ways; `keys`
// are added to both exchanges.
std::string writeRunScene(const std::string& label, const std::string& keys) {
  return test::writeAdapterScene("overlap-" + label, "scene: adapter-overlap\n"
                         "time: {window: 0.1, end: 0.1}\n"
                         "coupler: {connect-timeout: 20}\n"
                         "participants:\n"
                         "  Fluid: {solver: f, mesh: Fluid-Flag}\n"
                         "  Solid: {solver: s, mesh: Solid-Flag}\n"
                         "coupling:\n"
                         "  scheme: serial-explicit\n"
                         "  order: [Fluid, Solid]\n"
                         "  exchange:\n"
                         "    - {data: Pressure, from: Fluid, to: Solid, mapping: nearest-projection" + keys + "}\n"
                         "    - {data: Displacement, from: Solid, to: Fluid, mapping: nearest-projection" + keys + "}\n");
}

// A participant's whole run on the arc of radius 5 mm (`scale` times its coordinates), as a
// polyline of `segments` edges; returns the error it ended with ("" if none).
std::string coupledArc(const std::string& path, const std::string& name, int segments, double scale,
                       const std::string& reads, const std::string& writes) {
  try {
    Participant p(name, path);
    const std::string mesh = name + "-Flag";
    std::vector<double> coordinates;
    for (int i = 0; i <= segments; ++i) {
      const double angle = 0.2 + 2.4 * i / segments;
      coordinates.insert(coordinates.end(),
                         {scale * 0.005 * std::cos(angle), scale * 0.005 * std::sin(angle), 0.0});
    }
    std::vector<VertexID> ids(segments + 1);
    p.setMeshVertices(mesh, coordinates, ids);
    for (int i = 0; i < segments; ++i) p.setMeshEdge(mesh, ids[i], ids[i + 1]);
    p.initialize();
    std::vector<double> in(p.getDataDimensions(mesh, reads) * ids.size());
    std::vector<double> out(p.getDataDimensions(mesh, writes) * ids.size(), 1.0);
    while (p.isCouplingOngoing()) {
      const double dt = p.getMaxTimeStepSize();
      p.readData(mesh, reads, ids, dt, in);
      p.writeData(mesh, writes, ids, out);
      p.advance(dt);
    }
    p.finalize();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct RunResult {
  int coupler = -1;
  std::string fluid, solid;
};

// The coupler and both participants, each in a thread: Fluid on 40 edges, Solid on 57 scaled by
// `solidScale`.
RunResult runArcs(const std::string& path, double solidScale) {
  ::unsetenv("SYSTOLE_COUPLER");
  ::unsetenv("SYSTOLE_TOKEN");
  const config::Scene scene = config::loadScene(path);
  RunResult result;
  std::thread coupler([&] { result.coupler = daemon::Coupler(scene, "overlap-token").run(); });
  std::thread fluid([&] { result.fluid = coupledArc(path, "Fluid", 40, 1.0, "Displacement", "Pressure"); });
  std::thread solid([&] { result.solid = coupledArc(path, "Solid", 57, solidScale, "Pressure", "Displacement"); });
  fluid.join();
  solid.join();
  coupler.join();
  return result;
}

} // namespace

TEST_CASE("a 2D run with one interface in millimetres stops before its first window",
          "[adapter][edges][overlap]") {
  const RunResult refused = runArcs(writeRunScene("mm", ""), 1000.0);
  CHECK(refused.coupler == 1);
  for (const std::string& error : {refused.fluid, refused.solid}) {
    INFO(error);
    CHECK_THAT(error, Catch::Contains("the run was aborted: coupler stopped the run: ") &&
                          Catch::Contains("scene.yaml:11: exchange of Pressure: meshes Fluid-Flag "
                                          "(participant Fluid) and Solid-Flag (participant Solid) "
                                          "do not meet") &&
                          Catch::Contains("likely cause: mesh Solid-Flag (participant Solid) seems "
                                          "to be in millimetres while Fluid-Flag (participant "
                                          "Fluid) is in metres"));
  }
  // The same meshes in metres run; and in millimetres too once the check is switched off.
  const RunResult metres = runArcs(writeRunScene("m", ""), 1.0);
  CHECK(metres.coupler == 0);
  CHECK(metres.fluid.empty());
  CHECK(metres.solid.empty());
  const RunResult unchecked = runArcs(writeRunScene("off", ", check-overlap: false"), 1000.0);
  CHECK(unchecked.coupler == 0);
  CHECK(unchecked.fluid.empty());
  CHECK(unchecked.solid.empty());
}
