#pragma once
// One connection to one peer, whatever carries it (a TCP or Unix-domain socket, an MPI port).
// Received frames and the end of the connection arrive as Events in an Inbox, so a process waits
// on all its peers at once; sends are asynchronous and thread-safe. Heartbeats are handled here
// and never reach the Inbox.
#include "../protocol/Frame.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace systole::transport {

using ChannelId = std::uint64_t;

/// Channel ids unique within the process, whatever the transport.
inline ChannelId nextChannelId() {
  static std::atomic<ChannelId> next{1};
  return next++;
}

struct ChannelOptions {
  std::size_t maxPayload = protocol::kDefaultMaxPayload;
  double heartbeat = 1.0;    ///< [s] send a heartbeat after this much send silence
  double peerTimeout = 60.0; ///< [s] receive silence after which the peer counts as lost
  /// [s] silence allowed before markEstablished() (the handshake and the wait for the first
  /// Step), when longer than peerTimeout: setting up connections (an MPI accept on a loaded
  /// machine) may take longer than a live link may stay silent. The scenes pass
  /// coupler.connect-timeout. Used by the mpi-port transport.
  double firstFrameTimeout = 0.0;
};

class Channel {
public:
  explicit Channel(ChannelId id) : id_(id) {}
  virtual ~Channel() = default;
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  ChannelId id() const { return id_; }
  /// Queues a frame. Throws protocol::ProtocolError if it exceeds the frame limit; a transport
  /// failure later arrives as a Failed event.
  virtual void send(const protocol::Frame& frame) = 0;
  /// Same, taking the payload over: a transport that sends header and payload from separate
  /// buffers then copies nothing.
  virtual void send(protocol::Frame&& frame) { send(static_cast<const protocol::Frame&>(frame)); }
  /// Sends what is queued, then closes. No events are delivered for this channel afterwards.
  virtual void close() = 0;
  /// The run has started on this link (first Step sent or received): from now on peerTimeout
  /// bounds every silence. Until then firstFrameTimeout does, as while the coupler is still
  /// accepting other participants an MPI accept can stall its progress for seconds.
  virtual void markEstablished() {}

  /// Who is on the other end, for messages: "127.0.0.1:51234" until the handshake names it.
  std::string peer() const {
    std::lock_guard lock(peerMutex_);
    return peer_;
  }
  void setPeer(std::string name) {
    std::lock_guard lock(peerMutex_);
    peer_ = std::move(name);
  }

private:
  ChannelId id_;
  mutable std::mutex peerMutex_;
  std::string peer_;
};

} // namespace systole::transport
