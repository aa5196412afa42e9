#include "Frame.hpp"

#include <cstring>

namespace systole::protocol {

std::string toString(MessageType type) {
  switch (type) {
  case MessageType::Hello: return "Hello";
  case MessageType::Welcome: return "Welcome";
  case MessageType::Refuse: return "Refuse";
  case MessageType::Mesh: return "Mesh";
  case MessageType::Initialize: return "Initialize";
  case MessageType::Step: return "Step";
  case MessageType::Advance: return "Advance";
  case MessageType::Finalize: return "Finalize";
  case MessageType::Goodbye: return "Goodbye";
  case MessageType::Abort: return "Abort";
  case MessageType::Heartbeat: return "Heartbeat";
  }
  return "type " + std::to_string(static_cast<int>(type));
}

namespace {
void put32(std::uint8_t* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put16(std::uint8_t* out, std::uint16_t v) {
  out[0] = static_cast<std::uint8_t>(v);
  out[1] = static_cast<std::uint8_t>(v >> 8);
}
} // namespace

std::array<std::uint8_t, kHeaderSize> encodeHeader(MessageType type, std::size_t length,
                                                   std::uint32_t sequence, std::size_t maxPayload) {
  if (length > maxPayload)
    throw ProtocolError(toString(type) + " message of " +
                        std::to_string(length) + " bytes exceeds the frame limit of " +
                        std::to_string(maxPayload) + " bytes; raise coupler.max-frame-mib");
  std::array<std::uint8_t, kHeaderSize> h{};
  put32(h.data(), kMagic);
  put16(h.data() + 4, kProtocolVersion);
  put16(h.data() + 6, static_cast<std::uint16_t>(type));
  put32(h.data() + 8, static_cast<std::uint32_t>(length));
  put32(h.data() + 12, sequence);
  return h;
}

std::vector<std::uint8_t> encodeFrame(const Frame& frame, std::uint32_t sequence,
                                      std::size_t maxPayload) {
  const auto header = encodeHeader(frame.type, frame.payload.size(), sequence, maxPayload);
  std::vector<std::uint8_t> bytes(kHeaderSize + frame.payload.size());
  std::memcpy(bytes.data(), header.data(), kHeaderSize);
  if (!frame.payload.empty())
    std::memcpy(bytes.data() + kHeaderSize, frame.payload.data(), frame.payload.size());
  return bytes;
}

void setSequence(std::vector<std::uint8_t>& encoded, std::uint32_t sequence) {
  put32(encoded.data() + 12, sequence);
}

} // namespace systole::protocol
