// Edges travel from the adapter to the coupler: a participant on 2 ranks (two Participant objects
// over TCP, one thread each; no MPI needed) registers its polyline in two parts, and the
// coupler's ParticipantHub joins them with each rank's vertex offset, as it joins triangles.
#include "systole/Participant.hpp"
#include "common/protocol/Messages.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/SocketChannel.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "coupler/daemon/ParticipantHub.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace systole;

namespace {

std::string writeScene() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("systole-adapter-edges-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "scene.yaml").string();
  std::ofstream(path) << "scene: adapter-edges\n"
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
                         "    - {data: Displacement, from: Solid, to: Fluid}\n"
                         "output: {dir: " + (dir / "out").string() + "}\n";
  return path;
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
  transport::Inbox inbox;
  transport::IoThread io(inbox);
  transport::SocketListener listener(io.context(), "tcp://127.0.0.1:0", inbox, {});
  ::setenv("SYSTOLE_COUPLER", listener.address().c_str(), 1);
  ::setenv("SYSTOLE_TOKEN", "edges-token", 1);
  daemon::ParticipantHub hub(scene, "edges-token", inbox, &listener);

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
  ::unsetenv("SYSTOLE_COUPLER");
  ::unsetenv("SYSTOLE_TOKEN");
  for (const auto& e : errors) CHECK(e.empty());
}
