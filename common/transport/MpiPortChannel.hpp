#pragma once
// A Channel over an MPI intercommunicator made by MPI_Comm_connect/MPI_Comm_accept on a port
// (transport `mpi-port`). One frame travels as one MPI message of bytes (tag kFrameTag), encoded
// exactly as on TCP so the FrameDecoder checks it the same way; a clean close sends an empty
// message with kCloseTag, the MPI stand-in for TCP's end of stream. MPI never reports a dead
// peer, so the heartbeat watchdog (coupler.peer-timeout) is what detects a crash or a cut link.
#include "Channel.hpp"
#include "Inbox.hpp"
#include "Listener.hpp"
#include "../protocol/FrameDecoder.hpp"

#include <mpi.h>

#include <condition_variable>
#include <deque>
#include <thread>

namespace systole::transport {

class MpiPortChannel : public Channel {
public:
  static constexpr int kFrameTag = 17;
  static constexpr int kCloseTag = 18;

  /// `peer`: the rank in the intercommunicator's remote group this channel talks to.
  MpiPortChannel(ChannelId id, MPI_Comm intercomm, int peer, Inbox& inbox, ChannelOptions options);
  void send(const protocol::Frame& frame) override;
  void close() override;

  /// Progress thread only: one round of sends, receives and timers. True if anything moved.
  bool progress();
  /// Progress thread only: nothing more will happen on this channel.
  bool done() const { return done_; }
  bool closing() {
    std::lock_guard lock(mutex_);
    return closing_;
  }

private:
  struct PendingSend {
    std::vector<std::uint8_t> bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  void fail(const std::string& message);
  bool check(int rc, const char* what);

  MPI_Comm comm_;
  int peerRank_;
  Inbox& inbox_;
  ChannelOptions options_;
  protocol::FrameDecoder decoder_;
  std::mutex mutex_; ///< guards queued_, sequence_, closing_ (application threads vs progress)
  std::deque<std::vector<std::uint8_t>> queued_;
  std::uint32_t sequence_ = 0;
  bool closing_ = false;
  // Progress-thread state:
  std::deque<PendingSend> inFlight_;
  bool closeSent_ = false;
  bool done_ = false;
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
  std::string address() const override { return "mpi-port:" + port_; }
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

/// Connects to "mpi-port:NAME" within `timeout` seconds, else throws PeerError (the connect call
/// is left behind, and MpiEngine::shutdown will not wait for it). Collective over `group`: every
/// rank of a parallel participant calls it with MPI_COMM_WORLD, a serial one with MPI_COMM_SELF.
std::shared_ptr<MpiPortChannel> connectMpiPort(const std::string& address, Inbox& inbox,
                                               ChannelOptions options, double timeout,
                                               MPI_Comm group = MPI_COMM_SELF);

} // namespace systole::transport
