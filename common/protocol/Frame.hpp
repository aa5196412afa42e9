#pragma once
// Wire frames. Every message travels as one frame:
//
//   offset  size  field
//   0       4     magic    0x53595354 ("SYST", little endian)
//   4       2     version  protocol version (kProtocolVersion)
//   6       2     type     MessageType
//   8       4     length   payload bytes that follow (<= the channel's limit)
//   12      4     sequence 0, 1, 2, ... per direction of one connection
//   16      ...   payload  (layout per message, see Messages.hpp)
//
// All integers little endian. A frame that breaks any of these rules is a ProtocolError: the
// connection that sent it is closed and its peer named in the message.
#include "../Error.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace systole::protocol {

constexpr std::uint32_t kMagic = 0x53595354;
// 2: Advance carries the participant's solve time. 3: Mesh carries edges after quads.
// 4: Welcome and Step no longer carry what no participant read (window size and count, start).
constexpr std::uint16_t kProtocolVersion = 4;
constexpr std::size_t kHeaderSize = 16;
constexpr std::size_t kDefaultMaxPayload = 256u << 20; // 256 MiB, scene key coupler.max-frame-mib

enum class MessageType : std::uint16_t {
  Hello = 1,      ///< participant -> coupler: who I am, run token
  Welcome = 2,    ///< coupler -> participant: accepted
  Refuse = 3,     ///< coupler -> participant: not accepted, reason; connection closes
  Mesh = 4,       ///< participant -> coupler: one interface mesh
  Initialize = 5, ///< participant -> coupler: meshes sent, initial data attached
  Step = 6,       ///< coupler -> participant: data to read and what to do next
  Advance = 7,    ///< participant -> coupler: window done, data written
  Finalize = 8,   ///< participant -> coupler: leaving
  Goodbye = 9,    ///< coupler -> participant: acknowledged, connection closes
  Abort = 10,     ///< either way: the run is over because of an error, reason attached
  Heartbeat = 11, ///< either way: liveness only, never reaches the application
};
constexpr std::uint16_t kLastMessageType = 11;

/// Human name of a message type, for error messages ("Advance").
std::string toString(MessageType type);

/// A broken frame or message: wrong magic/version/type, oversize, truncated, out of order.
class ProtocolError : public PeerError {
public:
  using PeerError::PeerError;
};

struct Frame {
  MessageType type = MessageType::Heartbeat;
  std::vector<std::uint8_t> payload;
};

/// Header + payload as bytes, ready to be written. Throws ProtocolError when the payload exceeds
/// maxPayload (a bug or an interface too large for the configured limit).
std::vector<std::uint8_t> encodeFrame(const Frame& frame, std::uint32_t sequence,
                                      std::size_t maxPayload = kDefaultMaxPayload);

/// The header alone, for transports that send header and payload from separate buffers (no copy
/// of the payload). Same checks as encodeFrame.
std::array<std::uint8_t, kHeaderSize> encodeHeader(MessageType type, std::size_t length,
                                                   std::uint32_t sequence,
                                                   std::size_t maxPayload = kDefaultMaxPayload);

/// Rewrites the sequence field of an encoded frame (encoded early, numbered when it is sent).
void setSequence(std::vector<std::uint8_t>& encoded, std::uint32_t sequence);

} // namespace systole::protocol
