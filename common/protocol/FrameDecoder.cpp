#include "FrameDecoder.hpp"

#include <algorithm>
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
  // Whole frames are taken straight from the caller's bytes; a frame cut off after its header
  // grows in place as its payload arrives (one copy of each byte, into the payload itself).
  while (!bytes.empty()) {
    if (partialActive_) {
      const std::size_t take = std::min(bytes.size(), partialNeed_ - partial_.payload.size());
      partial_.payload.insert(partial_.payload.end(), bytes.begin(),
                              bytes.begin() + static_cast<std::ptrdiff_t>(take));
      bytes = bytes.subspan(take);
      if (partial_.payload.size() == partialNeed_) {
        ready_.push_back(std::move(partial_));
        partial_ = Frame{};
        partialActive_ = false;
        ++expectedSequence_;
      }
      continue;
    }
    if (!buffer_.empty()) { // completing a header
      const std::size_t take = std::min(bytes.size(), kHeaderSize - buffer_.size());
      buffer_.insert(buffer_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(take));
      bytes = bytes.subspan(take);
      if (buffer_.size() < kHeaderSize) return;
      startPartial(buffer_.data());
      buffer_.clear();
      continue;
    }
    bytes = bytes.subspan(parse(bytes));
    if (bytes.empty()) return;
    if (bytes.size() < kHeaderSize) {
      buffer_.assign(bytes.begin(), bytes.end());
      return;
    }
    startPartial(bytes.data()); // a complete header, its payload still incomplete
    bytes = bytes.subspan(kHeaderSize);
  }
}

void FrameDecoder::startPartial(const std::uint8_t* header) {
  const std::uint32_t length = check(header);
  partial_ = Frame{static_cast<MessageType>(get16(header + 6)), {}};
  partial_.payload.reserve(length);
  partialNeed_ = length;
  partialActive_ = true;
  if (length == 0) { // an empty frame whose header arrived in pieces
    ready_.push_back(std::move(partial_));
    partial_ = Frame{};
    partialActive_ = false;
    ++expectedSequence_;
  }
}

std::uint32_t FrameDecoder::check(const std::uint8_t* h) const {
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
  return length;
}

std::size_t FrameDecoder::parse(std::span<const std::uint8_t> bytes) {
  std::size_t offset = 0;
  while (bytes.size() - offset >= kHeaderSize) {
    const std::uint8_t* h = bytes.data() + offset;
    const std::uint32_t length = check(h);
    if (bytes.size() - offset < kHeaderSize + length) break; // wait for the rest
    Frame frame;
    frame.type = static_cast<MessageType>(get16(h + 6));
    frame.payload.assign(h + kHeaderSize, h + kHeaderSize + length);
    ready_.push_back(std::move(frame));
    ++expectedSequence_;
    offset += kHeaderSize + length;
  }
  return offset;
}

Frame FrameDecoder::take(const std::uint8_t* header, std::vector<std::uint8_t>&& payload) {
  const std::uint32_t length = check(header);
  if (length != payload.size())
    throw ProtocolError("truncated frame: header announces " + std::to_string(length) +
                        " payload bytes, the message carried " + std::to_string(payload.size()));
  ++expectedSequence_;
  return Frame{static_cast<MessageType>(get16(header + 6)), std::move(payload)};
}

std::optional<Frame> FrameDecoder::next() {
  if (ready_.empty()) return std::nullopt;
  Frame frame = std::move(ready_.front());
  ready_.pop_front();
  return frame;
}

void FrameDecoder::finish() const {
  if (pending() > 0)
    throw ProtocolError("truncated frame: connection closed with " +
                        std::to_string(pending()) + " bytes of an incomplete frame");
}

} // namespace systole::protocol
