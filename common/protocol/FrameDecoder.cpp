#include "FrameDecoder.hpp"

#include <sstream>

namespace systole::protocol {
namespace {
std::uint32_t get32(const std::uint8_t* in) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[i]) << (8 * i);
  return v;
}
std::uint16_t get16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}
} // namespace

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  if (buffer_.empty()) {
    // Fast path (one whole message per read, as over MPI): frames straight from the caller's
    // bytes, only an incomplete tail is buffered.
    const std::size_t used = parse(bytes);
    buffer_.assign(bytes.begin() + static_cast<std::ptrdiff_t>(used), bytes.end());
    return;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  const std::size_t used = parse(buffer_);
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(used));
}

std::size_t FrameDecoder::parse(std::span<const std::uint8_t> bytes) {
  std::size_t offset = 0;
  while (bytes.size() - offset >= kHeaderSize) {
    const std::uint8_t* h = bytes.data() + offset;
    if (get32(h) != kMagic)
      throw ProtocolError("garbled frame (bad magic number): not a Systole peer, or the stream "
                          "lost its framing");
    const std::uint16_t version = get16(h + 4);
    if (version != kProtocolVersion) {
      std::ostringstream msg;
      msg << "protocol version " << version << " but this build speaks " << kProtocolVersion
          << "; use the same Systole release for the coupler and every adapter";
      throw ProtocolError(msg.str());
    }
    const std::uint16_t type = get16(h + 6);
    if (type == 0 || type > kLastMessageType)
      throw ProtocolError("garbled frame (unknown message type " + std::to_string(type) + ")");
    const std::uint32_t length = get32(h + 8);
    if (length > maxPayload_)
      throw ProtocolError("oversized frame: " + std::to_string(length) + " bytes announced, the " +
                          "limit is " + std::to_string(maxPayload_) + " (coupler.max-frame-mib)");
    const std::uint32_t sequence = get32(h + 12);
    if (sequence != expectedSequence_)
      throw ProtocolError("out-of-order frame: sequence " + std::to_string(sequence) +
                          ", expected " + std::to_string(expectedSequence_));
    if (bytes.size() - offset < kHeaderSize + length) break; // wait for the rest
    Frame frame;
    frame.type = static_cast<MessageType>(type);
    frame.payload.assign(h + kHeaderSize, h + kHeaderSize + length);
    ready_.push_back(std::move(frame));
    ++expectedSequence_;
    offset += kHeaderSize + length;
  }
  return offset;
}

std::optional<Frame> FrameDecoder::next() {
  if (ready_.empty()) return std::nullopt;
  Frame frame = std::move(ready_.front());
  ready_.pop_front();
  return frame;
}

void FrameDecoder::finish() const {
  if (!buffer_.empty())
    throw ProtocolError("truncated frame: connection closed with " +
                        std::to_string(buffer_.size()) + " bytes of an incomplete frame");
}

} // namespace systole::protocol
