#pragma once
// A Channel over an MPI intercommunicator made by MPI_Comm_connect/MPI_Comm_accept on a port
// (transport `mpi-port`). One frame travels as one MPI message of bytes (tag kFrameTag), encoded
// exactly as on TCP so the FrameDecoder checks it the same way; a clean close sends an empty
// message with kCloseTag, the MPI stand-in for TCP's end of stream. MPI never reports a dead
// peer, so the heartbeat watchdog (coupler.peer-timeout) is what detects a crash or a cut link.
#include "Channel.hpp"
#include "Inbox.hpp"
#include "Address.hpp"
#include "Listener.hpp"
#include "../protocol/FrameDecoder.hpp"

#include <mpi.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <thread>

namespace systole::transport {

class MpiPortChannel : public Channel {
public:
  static constexpr int kFrameTag = 17;
  static constexpr int kCloseTag = 18;

  /// `peer`: the rank in the intercommunicator's remote group this channel talks to.
  /// `initiator`: this end connected (and speaks first). The accepting end sends nothing, not
  /// even a heartbeat, before the first frame arrived: see the file comment of the .cpp.
  MpiPortChannel(ChannelId id, MPI_Comm intercomm, int peer, Inbox& inbox, ChannelOptions options,
                 bool initiator);
  void send(const protocol::Frame& frame) override;
  void send(protocol::Frame&& frame) override;
  void close() override;
  void markEstablished() override { established_ = true; }

  /// Progress thread only: one round of sends, receives and timers. True if anything moved.
  bool progress();
  /// Progress thread only: nothing more will happen on this channel.
  bool done() const { return done_; }
  bool closing() {
    std::lock_guard lock(mutex_);
    return closing_;
  }

private:
  /// One frame in flight: header and payload sent in place as one MPI message (a struct
  /// datatype over both buffers), so the payload is never copied into a frame buffer.
  struct PendingSend {
    std::array<std::uint8_t, protocol::kHeaderSize> header{};
    std::vector<std::uint8_t> payload;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  void fail(const std::string& message);
  /// Pushes `event` unless close() was called: the Inbox may be gone by then (the progress
  /// thread outlives the process's inboxes; a late frame once pushed into a freed one).
  void deliver(Event event);
  bool check(int rc, const char* what);
  /// mutex_ held: starts MPI_Isend of `payload` (sent from the caller's thread, so a send does
  /// not wait for the progress thread to wake). False after a failed MPI call (error stored).
  bool startLocked(protocol::MessageType type, std::vector<std::uint8_t>&& payload);
  void receive(const MPI_Status& status);

  MPI_Comm comm_;
  int peerRank_;
  Inbox& inbox_;
  ChannelOptions options_;
  protocol::FrameDecoder decoder_;
  /// Guards inFlight_, sequence_, closing_, sendError_ (callers vs progress), and is held while
  /// delivering, so no event reaches the Inbox once close() returned.
  std::mutex mutex_;
  std::deque<PendingSend> inFlight_;
  std::uint32_t sequence_ = 0;
  bool closing_ = false;
  std::string sendError_; ///< an MPI_Isend failed on a caller's thread: fail() on progress
  // Progress-thread state:
  bool closeSent_ = false;
  bool done_ = false;
  bool initiator_ = false;
  bool heard_ = false; ///< a message arrived from the peer
  std::atomic<bool> established_{false};

  Inbox::Clock::time_point lastReceive_, lastSend_;
};

/// Opens an MPI port and accepts on a thread of its own until `expected` channels (plus one per
/// expectAnother()) arrived: MPI_Comm_accept cannot be cancelled, so it is only called while a
/// connection is still owed. One accept brings a whole participant: its N ranks connect
/// collectively (MPI_Comm_connect over the solver's MPI_COMM_WORLD), and each remote rank becomes
/// a channel of its own. (Ranks connecting one by one over MPI_COMM_SELF lose connections in
/// Open MPI 4.1 when several ranks of one job connect at once: measured 1 of 4 lost.)
class MpiPortListener : public Listener {
public:
  MpiPortListener(Inbox& inbox, ChannelOptions options, int expected);
  ~MpiPortListener() override;
  std::string address() const override { return MpiPortAddress{port_}.toString(); }
  void stop() override;
  void expectAnother() override;

private:
  void acceptLoop();
  Inbox& inbox_;
  ChannelOptions options_;
  std::string port_;
  std::mutex mutex_;
  std::condition_variable wake_;
  int owed_ = 0;
  bool stopping_ = false;
  bool accepting_ = false; ///< inside MPI_Comm_accept
  std::thread thread_;
};

/// One MPI job of a run connecting at a time: an exclusive flock() on a file in the run
/// directory, taken by rank 0 of the connecting group before MPI_Comm_connect and released once
/// the coupler has answered (Welcome), i.e. once its MPI_Comm_accept for this job has returned.
/// The coupler accepts one job at a time anyway; this keeps a second job's connect from meeting
/// an accept still busy with the first (defensive: the hangs measured in issue 8 came from two
/// runs starting at once on one machine, which this lock does not cover, see tests/CMakeLists).
class ConnectLock {
public:
  ConnectLock() = default;
  /// Waits up to `timeout` s for the lock at `path`; throws PeerError naming the file on expiry.
  ConnectLock(const std::string& path, double timeout);
  ~ConnectLock() { release(); }
  ConnectLock(ConnectLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  ConnectLock& operator=(ConnectLock&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  void release();

private:
  int fd_ = -1;
};

/// Connects to "mpi-port:NAME" within `timeout` seconds, else throws PeerError (the connect call
/// is left behind, and MpiEngine::shutdown will not wait for it). Collective over `group`: every
/// rank of a parallel participant calls it with MPI_COMM_WORLD, a serial one with MPI_COMM_SELF.
/// With a `lockPath`, rank 0 of `group` first takes a ConnectLock there (returned in `lock`,
/// to be released once the coupler answered); the wait counts against `timeout`.
std::shared_ptr<MpiPortChannel> connectMpiPort(const std::string& address, Inbox& inbox,
                                               ChannelOptions options, double timeout,
                                               MPI_Comm group = MPI_COMM_SELF,
                                               const std::string& lockPath = {},
                                               ConnectLock* lock = nullptr);

} // namespace systole::transport
