#pragma once
// A Channel over a stream socket (Boost.Asio): TCP, or a Unix-domain socket for participants on
// the coupler's host (`listen: unix`: no TCP/IP stack in the kernel, 30 % less per round trip
// measured here). All socket work runs as the IoThread's handlers (on whichever thread has its
// turn, see IoThread). The public methods run their work at once on the calling thread when no
// other thread is running the handlers, else post it. A frame that fits the socket's buffer is
// then written by one send call on the sending thread: no completion handler, no poll of the
// io_context (a coupling iteration of the solver dummies is four such frames). Lifetime:
// shared_ptr, kept alive by its pending handlers.
#include "Channel.hpp"
#include "Inbox.hpp"
#include "Listener.hpp"
#include "../protocol/FrameDecoder.hpp"

#include <boost/asio/generic/stream_protocol.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <array>
#include <atomic>
#include <deque>
#include <functional>

namespace systole::transport {

class SocketChannel : public Channel, public std::enable_shared_from_this<SocketChannel> {
public:
  using Socket = boost::asio::generic::stream_protocol::socket;
  /// `peerName`: who is on the other end until the handshake names it.
  SocketChannel(ChannelId id, Socket socket, std::string peerName, Inbox& inbox,
                ChannelOptions options);
  /// Begins reading and heartbeats. Call once, after the shared_ptr exists.
  void start();
  void send(const protocol::Frame& frame) override;
  void send(protocol::Frame&& frame) override;
  void close() override;

private:
  /// Runs `work` as a handler: here and now if this thread may and nothing posted before is
  /// still waiting (frames keep their order), else posted to whichever thread runs them next.
  void runOrPost(std::function<void()> work);
  void readMore();
  void onRead(const boost::system::error_code& ec, std::size_t n);
  void writeNext();
  /// Writes as much of the front frame as the socket takes without blocking; true once all of
  /// it is written. A broken connection fails the channel.
  bool writeDirect();
  void armTimer();
  void fail(const std::string& message);
  void shutdown();

  Socket socket_;
  boost::asio::steady_timer timer_;
  Inbox& inbox_;
  ChannelOptions options_;
  protocol::FrameDecoder decoder_;
  std::array<std::uint8_t, 1 << 16> readBuffer_{};
  /// Header and payload written from their own buffers (one gathered write, no frame copy).
  struct Outgoing {
    std::array<std::uint8_t, protocol::kHeaderSize> header{};
    std::vector<std::uint8_t> payload;
    std::size_t written = 0; ///< bytes of header + payload already sent
    std::array<boost::asio::const_buffer, 2> rest() const;
  };
  std::deque<Outgoing> writeQueue_;
  std::uint32_t sendSequence_ = 0;
  std::atomic<int> posted_{0}; ///< work posted by runOrPost and not run yet
  bool writing_ = false; ///< an async_write of the front frame is in flight
  bool closing_ = false; ///< close() requested: finish writes, then shut down
  bool done_ = false;    ///< no more events for this channel
  Inbox::Clock::time_point lastReceive_, lastSend_;
};

/// Accepts connections on tcp://HOST:PORT or unix:PATH and announces each as a Connected event.
class SocketListener : public Listener {
public:
  /// A unix: path left by a run that died is replaced. Throws PeerError naming the address when
  /// it cannot listen there.
  SocketListener(boost::asio::io_context& io, const std::string& address, Inbox& inbox,
                 ChannelOptions options);
  ~SocketListener() override;
  /// The bound address, with the actual port when the scene asked for port 0.
  std::string address() const override;
  /// Stops accepting; a unix: socket file is removed.
  void stop() override;

private:
  void acceptNext();
  boost::asio::io_context& io_;
  boost::asio::basic_socket_acceptor<boost::asio::generic::stream_protocol> acceptor_;
  Inbox& inbox_;
  ChannelOptions options_;
  std::string unixPath_; ///< empty for TCP
};

/// Connects to a listener at tcp://HOST:PORT or unix:PATH, retrying every 100 ms until `timeout`
/// seconds passed (the listener may not be up yet). Throws PeerError naming the address on expiry.
std::shared_ptr<SocketChannel> connectSocket(boost::asio::io_context& io, const std::string& address,
                                             Inbox& inbox, ChannelOptions options, double timeout);

} // namespace systole::transport
