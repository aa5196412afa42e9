// ParticipantHub, the coupler's side of every connection, against participants that speak the
// raw protocol over TCP (no adapter in between), so the test can also send what an adapter never
// would: a wrong token, a mesh twice, an Advance of another window.
#include "coupler/daemon/ParticipantHub.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "common/Error.hpp"
#include "common/protocol/Messages.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/SocketChannel.hpp"
#include "tests/support/LoopbackHub.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

using namespace systole;
using protocol::MessageType;

namespace {

// Fluid on 2 ranks, Solid on 1; Solid's displacement is initial data.
const config::Scene& scene() {
  static const config::Scene s = config::loadSceneFromString(
      "scene: hub-test\n"
      "time: {window: 0.1, end: 0.3}\n"
      "participants:\n"
      "  Fluid: {solver: f, mesh: Fluid-Mesh, ranks: 2}\n"
      "  Solid: {solver: s, mesh: Solid-Mesh}\n"
      "coupling:\n"
      "  scheme: serial-implicit\n"
      "  order: [Fluid, Solid]\n"
      "  exchange:\n"
      "    - {data: Pressure, from: Fluid, to: Solid}\n"
      "    - {data: Displacement, from: Solid, to: Fluid, initialize: true}\n"
      "  convergence: [{data: Displacement, relative: 1.0e-6}]\n",
      "hub.yaml");
  return s;
}

const std::string kToken = "hub-token";

// The coupler's end: a listener and the hub on it, in the test's thread.
struct Coupler : test::LoopbackHub {
  Coupler() : LoopbackHub(scene(), kToken) {}
};

// One participant rank speaking the protocol itself. Sends leave at once; replies wait in its
// inbox until the test takes them (the hub answers while the test thread runs it).
struct Rank {
  transport::Inbox inbox;
  transport::IoThread io{inbox};
  std::shared_ptr<transport::SocketChannel> channel;

  explicit Rank(const Coupler& c)
      : channel(transport::connectSocket(io.context(), c.listener.address(), inbox, {}, 5.0)) {}

  void hello(const std::string& name, int rank, int size, const std::string& token = kToken,
             const std::string& sceneName = "hub-test") {
    channel->send(protocol::encode(protocol::Hello{name, rank, size, token, sceneName}));
  }
  void mesh(const std::string& name, std::vector<double> coordinates,
            std::vector<std::int32_t> triangles = {}) {
    channel->send(protocol::encode(protocol::MeshMessage{name, std::move(coordinates),
                                                         std::move(triangles), {}, {}}));
  }
  void initialize(std::vector<protocol::DataBlock> data = {}) {
    channel->send(protocol::encode(protocol::Initialize{std::move(data)}));
  }
  void advance(long window, protocol::DataBlock block, double solveSeconds = 0.0) {
    channel->send(protocol::encode(protocol::Advance{window, {std::move(block)}, solveSeconds}));
  }
  // The next frame from the coupler (throws when none comes within 5 s).
  protocol::Frame receive() {
    auto event = inbox.pop(transport::Inbox::Clock::now() + std::chrono::seconds(5));
    if (!event || event->kind != transport::Event::Kind::Frame)
      throw std::runtime_error("no frame from the coupler: " + (event ? event->message : "timeout"));
    return std::move(event->frame);
  }
};

// x = first .. first + count - 1 on the x axis.
std::vector<double> line(int first, int count) {
  std::vector<double> c;
  for (int i = first; i < first + count; ++i) c.insert(c.end(), {double(i), 0.0, 0.0});
  return c;
}

// Both Fluid ranks (2 + 3 vertices, one triangle each) and Solid (4 vertices), initialized.
struct Everyone {
  Rank fluid0, fluid1, solid;
  explicit Everyone(Coupler& c) : fluid0(c), fluid1(c), solid(c) {
    fluid0.hello("Fluid", 0, 2);
    fluid0.mesh("Fluid-Mesh", {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    fluid0.initialize();
    fluid1.hello("Fluid", 1, 2);
    fluid1.mesh("Fluid-Mesh", {2, 0, 0, 3, 0, 0, 2, 1, 0}, {2, 1, 0});
    fluid1.initialize();
    solid.hello("Solid", 0, 1);
    solid.mesh("Solid-Mesh", line(0, 4));
    solid.initialize({protocol::DataBlock{"Solid-Mesh", "Displacement", 3, std::vector<double>(12, 0.5)}});
    c.hub.gather(10.0);
    for (Rank* r : {&fluid0, &fluid1, &solid}) CHECK(r->receive().type == MessageType::Welcome);
  }
};

// A Step of window `window` (0-based) of the scene's 0.1 s windows, without data.
protocol::Step windowStep(long window, bool writeCheckpoint = false) {
  protocol::Step step;
  step.window = window;
  step.windowSize = 0.1;
  step.writeCheckpoint = writeCheckpoint;
  return step;
}

std::string refusal(Rank& r) {
  const protocol::Frame f = r.receive();
  REQUIRE(f.type == MessageType::Refuse);
  return protocol::decodeRefuse(f).reason;
}

} // namespace

TEST_CASE("the hub joins a parallel participant's mesh parts in rank order", "[hub]") {
  Coupler c;
  Everyone all(c);
  const mesh::Mesh& fluid = c.hub.mesh("Fluid-Mesh");
  CHECK(fluid.owner == "Fluid");
  CHECK(fluid.vertexCount() == 6);
  CHECK(fluid.coordinates[9] == 2.0); // rank 1's first vertex follows rank 0's three
  CHECK(fluid.triangles == std::vector<std::int32_t>{0, 1, 2, 5, 4, 3});
  CHECK(c.hub.mesh("Solid-Mesh").vertexCount() == 4);
  REQUIRE(c.hub.initialData("Solid").size() == 1);
  CHECK(c.hub.initialData("Solid")[0].values == std::vector<double>(12, 0.5));
  CHECK(c.hub.initialData("Fluid").empty());
  c.hub.abortAll("test over");
}

TEST_CASE("a Step is cut per rank and the ranks' Advances are joined", "[hub]") {
  Coupler c;
  Everyone all(c);
  protocol::Step step = windowStep(0, true);
  step.data.push_back(protocol::DataBlock{"Fluid-Mesh", "Displacement", 3, {}});
  for (int v = 0; v < 18; ++v) step.data[0].values.push_back(v);
  c.hub.sendStep("Fluid", step);
  const protocol::Step part0 = protocol::decodeStep(all.fluid0.receive());
  const protocol::Step part1 = protocol::decodeStep(all.fluid1.receive());
  CHECK(part0.writeCheckpoint);
  CHECK(part1.windowSize == 0.1);
  CHECK(part0.data.at(0).values == std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(part1.data.at(0).values == std::vector<double>{9, 10, 11, 12, 13, 14, 15, 16, 17});

  all.fluid1.advance(0, protocol::DataBlock{"Fluid-Mesh", "Pressure", 1, {4, 5, 6}}, 0.25);
  all.fluid0.advance(0, protocol::DataBlock{"Fluid-Mesh", "Pressure", 1, {1, 2, 3}}, 0.5);
  const protocol::Advance whole = c.hub.awaitAdvance("Fluid");
  CHECK(whole.window == 0);
  CHECK(whole.solveSeconds == 0.5); // the slowest rank
  REQUIRE(whole.data.size() == 1);
  CHECK(whole.data[0].values == std::vector<double>{1, 2, 3, 4, 5, 6});

  // The end: every rank says Finalize and gets its Goodbye.
  protocol::Step finish;
  finish.action = protocol::StepAction::Finish;
  c.hub.sendStep("Fluid", finish);
  c.hub.sendStep("Solid", finish);
  for (Rank* r : {&all.fluid0, &all.fluid1, &all.solid}) {
    CHECK(protocol::decodeStep(r->receive()).action == protocol::StepAction::Finish);
    r->channel->send(protocol::encodeEmpty(MessageType::Finalize));
  }
  c.hub.finish(5.0);
  for (Rank* r : {&all.fluid0, &all.fluid1, &all.solid}) CHECK(r->receive().type == MessageType::Goodbye);
}

TEST_CASE("ranks that disagree about the window or their data stop the run", "[hub]") {
  Coupler c;
  Everyone all(c);
  SECTION("another window") {
    all.fluid0.advance(0, protocol::DataBlock{"Fluid-Mesh", "Pressure", 1, {1, 2, 3}});
    all.fluid1.advance(1, protocol::DataBlock{"Fluid-Mesh", "Pressure", 1, {4, 5, 6}});
    CHECK_THROWS_WITH(c.hub.awaitAdvance("Fluid"),
                      "participant 'Fluid' (rank 1/2) sent window 2 with 1 data while rank 0 sent "
                      "window 1 with 1 in window 1");
  }
  SECTION("other data") {
    all.fluid0.advance(0, protocol::DataBlock{"Fluid-Mesh", "Pressure", 1, {1, 2, 3}});
    all.fluid1.advance(0, protocol::DataBlock{"Fluid-Mesh", "Temperature", 1, {4, 5, 6}});
    CHECK_THROWS_WITH(c.hub.awaitAdvance("Fluid"),
                      Catch::StartsWith("participant 'Fluid' (rank 1/2) sent data 'Temperature' "
                                        "where rank 0 sent 'Pressure'"));
  }
  SECTION("not an Advance") {
    all.solid.mesh("Solid-Mesh", line(0, 4));
    CHECK_THROWS_WITH(c.hub.awaitAdvance("Solid"),
                      Catch::StartsWith("participant 'Solid' broke the protocol: expected a "
                                        "Advance message, got Mesh"));
  }
  c.hub.abortAll("test over");
}

TEST_CASE("a participant that disconnects or aborts is named with the window", "[hub]") {
  Coupler c;
  Everyone all(c);
  c.hub.sendStep("Solid", windowStep(1));
  SECTION("disconnect") {
    all.solid.channel->close();
    CHECK_THROWS_WITH(c.hub.awaitAdvance("Solid"),
                      "participant 'Solid' disconnected (the process died or closed its "
                      "connection) in window 2");
  }
  SECTION("abort") {
    all.solid.channel->send(protocol::encode(protocol::Abort{"solver diverged"}));
    CHECK_THROWS_WITH(c.hub.awaitAdvance("Solid"),
                      "participant 'Solid' aborted: solver diverged in window 2");
  }
  // Everyone still connected hears why the run ends.
  c.hub.abortAll("coupler stopped the run: Solid is gone");
  for (Rank* r : {&all.fluid0, &all.fluid1}) {
    const protocol::Frame f = r->receive();
    REQUIRE(f.type == MessageType::Abort);
    CHECK(protocol::decodeAbort(f).reason == "coupler stopped the run: Solid is gone");
  }
}

TEST_CASE("the hub refuses connections that are not of this run, saying why", "[hub]") {
  Coupler c;
  Rank token(c), other(c), unknown(c), ranks(c), twice(c), first(c);
  token.hello("Solid", 0, 1, "guessed");
  other.hello("Solid", 0, 1, kToken, "another-scene");
  unknown.hello("Fluids", 0, 1);
  ranks.hello("Fluid", 0, 1);
  first.hello("Solid", 0, 1);
  twice.hello("Solid", 0, 1);
  // Nobody initializes: gather gives up and says who never came and who never initialized.
  CHECK_THROWS_WITH(c.hub.gather(1.0),
                    "waited 1 s (coupler.connect-timeout) for participants: never connected: "
                    "Fluid rank 0, Fluid rank 1; connected but never called initialize(): Solid; "
                    "start them with the scene's solver command, or use `systole run`");
  CHECK_THAT(refusal(token), Catch::StartsWith("wrong run token for participant 'Solid'"));
  CHECK(refusal(other) == "participant 'Solid' was started with scene 'another-scene', this "
                          "coupler runs 'hub-test'");
  CHECK(refusal(unknown) == "unknown participant 'Fluids' (the scene has: Fluid, Solid)");
  CHECK(refusal(ranks) == "participant 'Fluid' connected as rank 0 of 1, but the scene gives it "
                          "2 rank(s) (participants.Fluid.ranks)");
  // Two ranks 0 of Solid: whichever Hello came first is welcomed, the other refused.
  const protocol::Frame a = first.receive(), b = twice.receive();
  REQUIRE((a.type == MessageType::Welcome) != (b.type == MessageType::Welcome));
  CHECK(protocol::decodeRefuse(a.type == MessageType::Refuse ? a : b).reason ==
        "participant 'Solid' is already connected");
  c.hub.abortAll("test over");
}

TEST_CASE("setup messages out of order or not in the scene are protocol breaks", "[hub]") {
  Coupler c;
  Rank solid(c);
  solid.hello("Solid", 0, 1);
  SECTION("a mesh the scene does not give it") {
    solid.mesh("Fluid-Mesh", line(0, 2));
    CHECK_THROWS_WITH(c.hub.gather(5.0), "participant 'Solid' broke the protocol: sent mesh "
                                         "'Fluid-Mesh', which the scene does not give it during start-up");
  }
  SECTION("a mesh twice") {
    solid.mesh("Solid-Mesh", line(0, 2));
    solid.mesh("Solid-Mesh", line(0, 2));
    CHECK_THROWS_WITH(c.hub.gather(5.0), "participant 'Solid' broke the protocol: sent mesh "
                                         "'Solid-Mesh' twice during start-up");
  }
  SECTION("initialize without its mesh") {
    solid.initialize();
    CHECK_THROWS_WITH(c.hub.gather(5.0), "participant 'Solid' broke the protocol: called "
                                         "initialize() without defining mesh 'Solid-Mesh' during start-up");
  }
  SECTION("an Advance before initialize") {
    solid.advance(0, protocol::DataBlock{"Solid-Mesh", "Displacement", 3, {}});
    CHECK_THROWS_WITH(c.hub.gather(5.0), "participant 'Solid' broke the protocol: sent Advance "
                                         "before initialize() completed during start-up");
  }
  SECTION("a cell naming a vertex the part does not have") {
    Rank fluid0(c), fluid1(c);
    fluid0.hello("Fluid", 0, 2);
    fluid0.mesh("Fluid-Mesh", line(0, 3), {0, 1, 3});
    fluid0.initialize();
    fluid1.hello("Fluid", 1, 2);
    fluid1.mesh("Fluid-Mesh", line(3, 3));
    fluid1.initialize();
    // Named is the rank whose Initialize completed the mesh: either, by arrival.
    CHECK_THROWS_WITH(c.hub.gather(5.0),
                      Catch::StartsWith("participant 'Fluid' (rank ") &&
                          Catch::Contains("broke the protocol: mesh 'Fluid-Mesh': a cell names "
                                          "vertex 3 of a part with 3 vertices during start-up"));
  }
  c.hub.abortAll("test over");
}
