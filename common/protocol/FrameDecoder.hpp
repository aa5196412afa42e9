#pragma once
// Incremental frame decoder: feed it bytes as they arrive, take complete frames out. Holds one
// connection's receive state (sequence number, partial frame). Validation happens as soon as the
// header is complete, so an oversized length is refused before any payload is buffered.
#include "Frame.hpp"

#include <deque>
#include <optional>
#include <span>

namespace systole::protocol {

class FrameDecoder {
public:
  explicit FrameDecoder(std::size_t maxPayload = kDefaultMaxPayload) : maxPayload_(maxPayload) {}

  /// Appends received bytes. Throws ProtocolError on the first invalid header (magic, version,
  /// type, length over the limit, sequence out of order); the decoder is unusable afterwards.
  void feed(std::span<const std::uint8_t> bytes);
  /// The next complete frame, if any.
  std::optional<Frame> next();
  /// Call when the peer closed the stream: throws ProtocolError if a frame was cut off.
  void finish() const;
  /// Bytes of an incomplete frame currently buffered.
  std::size_t pending() const {
    return buffer_.size() + (partialActive_ ? kHeaderSize + partial_.payload.size() : 0);
  }

  /// A frame whose header and payload arrived in separate buffers (one MPI message received
  /// straight into the payload's vector): checks the header as feed() would, takes the payload
  /// without copying it. Pre: nothing pending.
  Frame take(const std::uint8_t* header, std::vector<std::uint8_t>&& payload);

private:
  /// Validates one header; returns its payload length.
  std::uint32_t check(const std::uint8_t* header) const;
  /// Begins a frame whose (checked) header is complete and whose payload is not.
  void startPartial(const std::uint8_t* header);
  /// Takes every complete frame from the start of `bytes`; returns the bytes used.
  std::size_t parse(std::span<const std::uint8_t> bytes);

  std::size_t maxPayload_;
  std::vector<std::uint8_t> buffer_; ///< an incomplete header
  Frame partial_;                     ///< a frame whose payload is still arriving
  std::size_t partialNeed_ = 0;
  bool partialActive_ = false;
  std::deque<Frame> ready_;
  std::uint32_t expectedSequence_ = 0;
};

} // namespace systole::protocol
