#include "Messages.hpp"

#include "Bytes.hpp"

namespace systole::protocol {
namespace {

Frame frameOf(MessageType type, ByteWriter& w) { return Frame{type, w.take()}; }

ByteReader readerFor(const Frame& frame, MessageType expected) {
  if (frame.type != expected)
    throw ProtocolError("expected a " + toString(expected) + " message, got " +
                        toString(frame.type));
  return ByteReader(frame.payload, toString(expected));
}

void putBlocks(ByteWriter& w, const std::vector<DataBlock>& blocks) {
  std::size_t size = 4;
  for (const auto& b : blocks) size += 24 + b.mesh.size() + b.data.size() + 8 * b.values.size();
  w.reserve(size);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(blocks.size()));
  for (const auto& b : blocks) {
    w.putString(b.mesh);
    w.putString(b.data);
    w.put<std::int32_t>(b.dimension);
    w.putArray<double>(b.values);
  }
}

std::vector<DataBlock> getBlocks(ByteReader& r) {
  const auto n = r.get<std::uint32_t>();
  std::vector<DataBlock> blocks;
  for (std::uint32_t i = 0; i < n; ++i) {
    DataBlock b;
    b.mesh = r.getString();
    b.data = r.getString();
    b.dimension = r.get<std::int32_t>();
    b.values = r.getArray<double>();
    blocks.push_back(std::move(b));
  }
  return blocks;
}

/// Refuse and Abort: a reason and nothing else.
Frame encodeReason(MessageType type, const std::string& reason) {
  ByteWriter w;
  w.putString(reason);
  return frameOf(type, w);
}
std::string decodeReason(const Frame& f, MessageType type) {
  auto r = readerFor(f, type);
  std::string reason = r.getString();
  r.expectEnd();
  return reason;
}

} // namespace

Frame encode(const Hello& m) {
  ByteWriter w;
  w.putString(m.participant);
  w.put<std::int32_t>(m.rank);
  w.put<std::int32_t>(m.size);
  w.putString(m.token);
  w.putString(m.scene);
  return frameOf(MessageType::Hello, w);
}
Hello decodeHello(const Frame& f) {
  auto r = readerFor(f, MessageType::Hello);
  Hello m;
  m.participant = r.getString();
  m.rank = r.get<std::int32_t>();
  m.size = r.get<std::int32_t>();
  m.token = r.getString();
  m.scene = r.getString();
  r.expectEnd();
  return m;
}

Frame encode(const Welcome& m) {
  ByteWriter w;
  w.put<std::uint8_t>(m.implicit ? 1 : 0);
  return frameOf(MessageType::Welcome, w);
}
Welcome decodeWelcome(const Frame& f) {
  auto r = readerFor(f, MessageType::Welcome);
  Welcome m;
  m.implicit = r.get<std::uint8_t>() != 0;
  r.expectEnd();
  return m;
}

Frame encode(const Refuse& m) { return encodeReason(MessageType::Refuse, m.reason); }
Refuse decodeRefuse(const Frame& f) { return Refuse{decodeReason(f, MessageType::Refuse)}; }

Frame encode(const MeshMessage& m) {
  ByteWriter w;
  w.putString(m.mesh);
  w.putArray<double>(m.coordinates);
  w.putArray<std::int32_t>(m.triangles);
  w.putArray<std::int32_t>(m.quads);
  w.putArray<std::int32_t>(m.edges);
  return frameOf(MessageType::Mesh, w);
}
MeshMessage decodeMesh(const Frame& f) {
  auto r = readerFor(f, MessageType::Mesh);
  MeshMessage m;
  m.mesh = r.getString();
  m.coordinates = r.getArray<double>();
  m.triangles = r.getArray<std::int32_t>();
  m.quads = r.getArray<std::int32_t>();
  m.edges = r.getArray<std::int32_t>();
  r.expectEnd();
  return m;
}

Frame encode(const Initialize& m) {
  ByteWriter w;
  putBlocks(w, m.data);
  return frameOf(MessageType::Initialize, w);
}
Initialize decodeInitialize(const Frame& f) {
  auto r = readerFor(f, MessageType::Initialize);
  Initialize m{getBlocks(r)};
  r.expectEnd();
  return m;
}

Frame encode(const Step& m) {
  ByteWriter w;
  w.put<std::uint8_t>(static_cast<std::uint8_t>(m.action));
  w.put<std::uint8_t>(m.writeCheckpoint ? 1 : 0);
  w.put<std::int64_t>(m.window);
  w.put<double>(m.windowSize);
  putBlocks(w, m.data);
  return frameOf(MessageType::Step, w);
}
Step decodeStep(const Frame& f) {
  auto r = readerFor(f, MessageType::Step);
  Step m;
  const auto action = r.get<std::uint8_t>();
  if (action > static_cast<std::uint8_t>(StepAction::Finish))
    throw ProtocolError("garbled Step message: unknown action " + std::to_string(action));
  m.action = static_cast<StepAction>(action);
  m.writeCheckpoint = r.get<std::uint8_t>() != 0;
  m.window = r.get<std::int64_t>();
  m.windowSize = r.get<double>();
  m.data = getBlocks(r);
  r.expectEnd();
  return m;
}

Frame encode(const Advance& m) {
  ByteWriter w;
  w.put<std::int64_t>(m.window);
  w.put<double>(m.solveSeconds);
  putBlocks(w, m.data);
  return frameOf(MessageType::Advance, w);
}
Advance decodeAdvance(const Frame& f) {
  auto r = readerFor(f, MessageType::Advance);
  Advance m;
  m.window = r.get<std::int64_t>();
  m.solveSeconds = r.get<double>();
  m.data = getBlocks(r);
  r.expectEnd();
  return m;
}

Frame encode(const Abort& m) { return encodeReason(MessageType::Abort, m.reason); }
Abort decodeAbort(const Frame& f) { return Abort{decodeReason(f, MessageType::Abort)}; }

Frame encodeEmpty(MessageType type) { return Frame{type, {}}; }

} // namespace systole::protocol
