// Framing: every way a byte stream can be wrong is a ProtocolError with a readable reason, never
// a crash or a silent misread.
#include "common/protocol/FrameDecoder.hpp"
#include "common/protocol/Messages.hpp"

#include <catch2/catch.hpp>

using namespace systole::protocol;

namespace {
std::vector<std::uint8_t> bytesOf(const Frame& f, std::uint32_t seq) { return encodeFrame(f, seq); }
Frame helloFrame() { return encode(Hello{"Fluid", 0, 1, "token", "scene"}); }
} // namespace

TEST_CASE("frames round-trip, also when split at every byte", "[protocol]") {
  auto a = bytesOf(helloFrame(), 0);
  auto b = bytesOf(encodeEmpty(MessageType::Finalize), 1);
  std::vector<std::uint8_t> stream(a);
  stream.insert(stream.end(), b.begin(), b.end());
  FrameDecoder decoder;
  for (auto byte : stream) decoder.feed(std::span<const std::uint8_t>(&byte, 1));
  auto first = decoder.next();
  REQUIRE(first);
  CHECK(decodeHello(*first).participant == "Fluid");
  auto second = decoder.next();
  REQUIRE(second);
  CHECK(second->type == MessageType::Finalize);
  CHECK_FALSE(decoder.next());
  CHECK_NOTHROW(decoder.finish());
}

TEST_CASE("a truncated frame is reported when the stream ends", "[protocol]") {
  auto bytes = bytesOf(helloFrame(), 0);
  bytes.resize(bytes.size() - 3);
  FrameDecoder decoder;
  decoder.feed(bytes);
  CHECK_FALSE(decoder.next());
  CHECK_THROWS_WITH(decoder.finish(), Catch::Contains("truncated frame"));
}

TEST_CASE("an oversized frame is refused from its header, before the payload", "[protocol]") {
  Frame big{MessageType::Advance, std::vector<std::uint8_t>(2000, 0)};
  auto bytes = encodeFrame(big, 0, 4096);
  FrameDecoder decoder(1000);
  const std::vector<std::uint8_t> header(bytes.begin(), bytes.begin() + kHeaderSize);
  CHECK_THROWS_WITH(decoder.feed(header), Catch::Contains("oversized frame") &&
                                              Catch::Contains("2000 bytes"));
  CHECK_THROWS_WITH(encodeFrame(big, 0, 1000), Catch::Contains("exceeds the frame limit"));
}

TEST_CASE("garbage, a foreign version, an unknown type and reordering are refused", "[protocol]") {
  SECTION("garbage") {
    FrameDecoder decoder;
    const std::string text = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
    CHECK_THROWS_WITH(decoder.feed(std::vector<std::uint8_t>(text.begin(), text.end())),
                      Catch::Contains("bad magic"));
  }
  SECTION("version") {
    auto bytes = bytesOf(helloFrame(), 0);
    bytes[4] = 99;
    FrameDecoder decoder;
    CHECK_THROWS_WITH(decoder.feed(bytes), Catch::Contains("protocol version 99"));
  }
  SECTION("type") {
    auto bytes = bytesOf(helloFrame(), 0);
    bytes[6] = 77;
    FrameDecoder decoder;
    CHECK_THROWS_WITH(decoder.feed(bytes), Catch::Contains("unknown message type 77"));
  }
  SECTION("out of order") {
    FrameDecoder decoder;
    decoder.feed(bytesOf(helloFrame(), 0));
    CHECK_THROWS_WITH(decoder.feed(bytesOf(helloFrame(), 2)),
                      Catch::Contains("out-of-order") && Catch::Contains("expected 1"));
  }
}

TEST_CASE("a mesh carries its edges after the quads; older peers are refused", "[protocol]") {
  const MeshMessage mesh{"Fluid-Flag", {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2},
                         {0, 1, 2, 3}, {0, 1, 1, 2, 2, 3, 3, 0}};
  const MeshMessage back = decodeMesh(encode(mesh));
  CHECK(back.mesh == "Fluid-Flag");
  CHECK(back.coordinates == mesh.coordinates);
  CHECK(back.triangles == mesh.triangles);
  CHECK(back.quads == mesh.quads);
  CHECK(back.edges == mesh.edges);
  // Edges only (a 2D interface): the other lists stay empty.
  const MeshMessage polyline = decodeMesh(encode(MeshMessage{"L", {0, 0, 0, 1, 0, 0}, {}, {}, {0, 1}}));
  CHECK(polyline.triangles.empty());
  CHECK(polyline.quads.empty());
  CHECK(polyline.edges == std::vector<std::int32_t>{0, 1});

  // A Mesh payload from before edges ends after the quads: it is cut short.
  Frame old = encode(MeshMessage{"M", {0, 0, 0}, {}, {}, {}});
  old.payload.resize(old.payload.size() - 8); // the (empty) edge array's 64-bit length
  CHECK_THROWS_WITH(decodeMesh(old), Catch::Contains("garbled Mesh"));
  // And the header already tells such a peer apart (the version was bumped with the edges).
  auto bytes = encodeFrame(encode(mesh), 0);
  const int older = kProtocolVersion - 1;
  bytes[4] = static_cast<std::uint8_t>(older);
  bytes[5] = 0;
  FrameDecoder decoder;
  CHECK_THROWS_WITH(decoder.feed(bytes),
                    Catch::Contains("protocol version " + std::to_string(older) +
                                    " but this build speaks " + std::to_string(kProtocolVersion)));
}

TEST_CASE("messages round-trip and garbled payloads are refused", "[protocol]") {
  Step step;
  step.action = StepAction::RepeatWindow;
  step.writeCheckpoint = true;
  step.window = 41;
  step.windowSize = 0.01;
  step.data.push_back(DataBlock{"Fluid-Nodes", "CrossSectionLength", 1, {1.0, 2.0, 3.5}});
  const Step back = decodeStep(encode(step));
  CHECK(back.action == StepAction::RepeatWindow);
  CHECK(back.writeCheckpoint);
  CHECK(back.window == 41);
  CHECK(back.windowSize == 0.01);
  REQUIRE(back.data.size() == 1);
  CHECK(back.data[0].values == std::vector<double>{1.0, 2.0, 3.5});

  MeshMessage mesh{"M", {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {}, {}};
  CHECK(decodeMesh(encode(mesh)).triangles == mesh.triangles);

  Frame cut = encode(step);
  cut.payload.resize(cut.payload.size() - 5);
  CHECK_THROWS_WITH(decodeStep(cut), Catch::Contains("garbled Step"));
  Frame longer = encode(step);
  longer.payload.push_back(0);
  CHECK_THROWS_WITH(decodeStep(longer), Catch::Contains("trailing bytes"));
  // An array length that claims more than the payload holds must not allocate or read past it.
  Frame lying = encode(Advance{0, {DataBlock{"M", "D", 1, {1.0}}}});
  lying.payload[lying.payload.size() - 16] = 0xff;
  CHECK_THROWS_AS(decodeAdvance(lying), ProtocolError);
  CHECK_THROWS_WITH(decodeStep(encode(Refuse{"no"})), Catch::Contains("expected a Step"));
}

TEST_CASE("an Advance carries the solver's solve time", "[protocol]") {
  Advance advance{7, {DataBlock{"Solid-Nodes", "Displacement", 3, {0.5, -1.0, 2.0}}}, 0.0421};
  const Advance back = decodeAdvance(encode(advance));
  CHECK(back.window == 7);
  CHECK(back.solveSeconds == 0.0421);
  REQUIRE(back.data.size() == 1);
  CHECK(back.data[0].values == std::vector<double>{0.5, -1.0, 2.0});
}

TEST_CASE("Welcome, Refuse and Abort round-trip; each decoder takes only its own type", "[protocol]") {
  CHECK(decodeWelcome(encode(Welcome{true})).implicit);
  CHECK_FALSE(decodeWelcome(encode(Welcome{false})).implicit);
  CHECK(decodeRefuse(encode(Refuse{"wrong run token"})).reason == "wrong run token");
  CHECK(decodeAbort(encode(Abort{"solver diverged"})).reason == "solver diverged");
  CHECK(decodeAbort(encode(Abort{""})).reason.empty());
  // Refuse and Abort share a layout: the type in the header still tells them apart.
  CHECK_THROWS_WITH(decodeAbort(encode(Refuse{"no"})), Catch::Contains("got Refuse"));
  CHECK_THROWS_WITH(decodeRefuse(encode(Abort{"no"})), Catch::Contains("got Abort"));
  Frame longer = encode(Abort{"x"});
  longer.payload.push_back(0);
  CHECK_THROWS_WITH(decodeAbort(longer), Catch::Contains("trailing bytes"));
}
