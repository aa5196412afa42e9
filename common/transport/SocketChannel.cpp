#include "SocketChannel.hpp"

#include "Address.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <future>
#include <optional>
#include <thread>

namespace systole::transport {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using generic = asio::generic::stream_protocol;

namespace {
/// The IP endpoint held as a generic one.
tcp::endpoint ipEndpoint(const generic::endpoint& ep) {
  tcp::endpoint ip;
  std::memcpy(ip.data(), ep.data(), std::min<std::size_t>(ep.size(), ip.capacity()));
  return ip;
}
/// "HOST:PORT" of an IP endpoint held as a generic one.
std::string hostAndPort(const generic::endpoint& ep) {
  const tcp::endpoint ip = ipEndpoint(ep);
  return ip.address().to_string() + ":" + std::to_string(ip.port());
}
/// "HOST:PORT" of a TCP peer; a Unix-domain peer is a process on this host.
std::string peerName(const SocketChannel::Socket& socket) {
  boost::system::error_code ec;
  const generic::endpoint ep = socket.remote_endpoint(ec);
  if (ec) return "unknown peer";
  return ep.protocol().family() == AF_UNIX ? "a local process" : hostAndPort(ep);
}
std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}
} // namespace

SocketChannel::SocketChannel(ChannelId id, Socket socket, std::string peerName, Inbox& inbox,
                             ChannelOptions options)
    : Channel(id), socket_(std::move(socket)), timer_(socket_.get_executor()), inbox_(inbox),
      options_(options), decoder_(options.maxPayload) {
  setPeer(std::move(peerName));
  boost::system::error_code ignored;
  // Small control messages must not wait (TCP only: a Unix socket refuses the option, harmlessly).
  socket_.set_option(tcp::no_delay(true), ignored);
  socket_.non_blocking(true, ignored); // writeDirect must never block
  lastReceive_ = lastSend_ = Inbox::Clock::now();
}

void SocketChannel::start() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] {
    self->readMore();
    self->armTimer();
  });
}

void SocketChannel::send(const protocol::Frame& frame) { send(protocol::Frame(frame)); }

void SocketChannel::send(protocol::Frame&& frame) {
  if (frame.payload.size() > options_.maxPayload)
    throw protocol::ProtocolError(protocol::toString(frame.type) + " message to " + peer() +
                                  " has " + std::to_string(frame.payload.size()) +
                                  " bytes, over the frame limit of " +
                                  std::to_string(options_.maxPayload) +
                                  "; raise coupler.max-frame-mib");
  // The payload moves into the handler (no copy); the header is made there, where the sequence
  // order is kept.
  auto out = std::make_shared<Outgoing>();
  out->payload = std::move(frame.payload);
  runOrPost([self = shared_from_this(), out, type = frame.type] {
    if (self->done_ || self->closing_) return;
    out->header = protocol::encodeHeader(type, out->payload.size(), self->sendSequence_++,
                                         self->options_.maxPayload);
    self->writeQueue_.push_back(std::move(*out));
    self->writeNext();
  });
}

void SocketChannel::runOrPost(std::function<void()> work) {
  EventPump* pump = inbox_.pump();
  bool ran = false;
  if (pump && posted_ == 0)
    pump->runHere([&] {
      if (posted_ != 0) return; // posted by another thread meanwhile: queue behind it
      work();
      ran = true;
    });
  if (ran) return;
  ++posted_;
  asio::post(socket_.get_executor(), [self = shared_from_this(), work = std::move(work)] {
    --self->posted_;
    work();
  });
  if (pump) pump->runReady(); // runs it here after all if the other thread let go meanwhile
}

void SocketChannel::close() {
  runOrPost([self = shared_from_this()] {
    if (self->done_) return;
    self->closing_ = true;
    if (!self->writing_) self->shutdown();
  });
}

void SocketChannel::readMore() {
  socket_.async_read_some(asio::buffer(readBuffer_),
                          [self = shared_from_this()](const boost::system::error_code& ec,
                                                      std::size_t n) { self->onRead(ec, n); });
}

void SocketChannel::onRead(const boost::system::error_code& ec, std::size_t n) {
  if (done_) return;
  if (ec) {
    if (closing_) return shutdown();
    if (ec == asio::error::eof) {
      if (decoder_.pending() > 0) {
        try {
          decoder_.finish();
        } catch (const protocol::ProtocolError& e) {
          return fail(e.what());
        }
      }
      done_ = true;
      inbox_.push(Event{Event::Kind::Closed, id(), {}, "closed the connection", nullptr});
      return shutdown();
    }
    return fail("connection lost: " + ec.message());
  }
  lastReceive_ = Inbox::Clock::now();
  try {
    decoder_.feed(std::span<const std::uint8_t>(readBuffer_.data(), n));
    while (auto frame = decoder_.next()) {
      if (frame->type == protocol::MessageType::Heartbeat) continue;
      inbox_.push(Event{Event::Kind::Frame, id(), std::move(*frame), {}, nullptr});
    }
  } catch (const protocol::ProtocolError& e) {
    return fail(e.what());
  }
  readMore();
}

std::array<asio::const_buffer, 2> SocketChannel::Outgoing::rest() const {
  const std::size_t inHeader = std::min(written, header.size());
  return {asio::buffer(header) + inHeader, asio::buffer(payload) + (written - inHeader)};
}

bool SocketChannel::writeDirect() {
  Outgoing& out = writeQueue_.front();
  boost::system::error_code ec;
  out.written += socket_.send(out.rest(), 0, ec); // non-blocking (see the constructor)
  if (ec && ec != asio::error::would_block && ec != asio::error::try_again)
    fail("send failed: " + ec.message());
  return out.written == out.header.size() + out.payload.size();
}

void SocketChannel::writeNext() {
  while (!writing_ && !done_ && !writeQueue_.empty()) {
    if (writeDirect()) {
      lastSend_ = Inbox::Clock::now();
      writeQueue_.pop_front();
      continue;
    }
    if (done_) return;
    // The socket's buffer is full: the rest goes out as the peer reads, from the handlers.
    writing_ = true;
    asio::async_write(socket_, writeQueue_.front().rest(),
                      [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
                        self->writing_ = false;
                        if (self->done_) return;
                        if (ec) return self->fail("send failed: " + ec.message());
                        self->lastSend_ = Inbox::Clock::now();
                        self->writeQueue_.pop_front();
                        self->writeNext();
                      });
    return;
  }
  if (!writing_ && !done_ && closing_) shutdown();
}

void SocketChannel::armTimer() {
  if (done_) return;
  timer_.expires_after(millis(std::min(options_.heartbeat, options_.peerTimeout / 4)));
  timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (ec || self->done_) return;
    const auto now = Inbox::Clock::now();
    const double silent = std::chrono::duration<double>(now - self->lastReceive_).count();
    if (silent > self->options_.peerTimeout)
      return self->fail("no data or heartbeat for " + std::to_string(static_cast<int>(silent)) +
                        " s (coupler.peer-timeout): the peer hangs or the link is cut");
    const double quiet = std::chrono::duration<double>(now - self->lastSend_).count();
    if (!self->closing_ && quiet >= self->options_.heartbeat && self->writeQueue_.empty()) {
      self->writeQueue_.push_back(Outgoing{
          protocol::encodeHeader(protocol::MessageType::Heartbeat, 0, self->sendSequence_++), {}});
      self->writeNext();
    }
    self->armTimer();
  });
}

void SocketChannel::fail(const std::string& message) {
  if (done_) return;
  done_ = true;
  if (!closing_) inbox_.push(Event{Event::Kind::Failed, id(), {}, message, nullptr});
  shutdown();
}

void SocketChannel::shutdown() {
  done_ = true;
  boost::system::error_code ignored;
  timer_.cancel();
  socket_.shutdown(asio::socket_base::shutdown_both, ignored);
  socket_.close(ignored);
}

// --- listener --------------------------------------------------------------------------------

SocketListener::SocketListener(asio::io_context& io, const std::string& address, Inbox& inbox,
                               ChannelOptions options)
    : io_(io), acceptor_(io), inbox_(inbox), options_(options) {
  boost::system::error_code ec;
  generic::endpoint endpoint;
  if (UnixAddress::matches(address)) {
    unixPath_ = UnixAddress::parse(address).path;
    std::error_code stale;
    std::filesystem::remove(unixPath_, stale); // left by a run that died; the address file guards live ones
    endpoint = asio::local::stream_protocol::endpoint(unixPath_);
  } else {
    const TcpAddress parsed = TcpAddress::parse(address);
    tcp::resolver resolver(io);
    auto endpoints = resolver.resolve(parsed.host, std::to_string(parsed.port), ec);
    if (ec || endpoints.empty())
      throw PeerError("cannot resolve listen address " + address + ": " + ec.message());
    endpoint = endpoints.begin()->endpoint();
  }
  ec.clear();
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec && unixPath_.empty()) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw PeerError("cannot listen on " + address + ": " + ec.message() +
                    (unixPath_.empty() ? " (is another coupler using the port? use port 0 for any free port)"
                                       : " (is the output directory writable?)"));
  asio::post(io_, [this] { acceptNext(); });
}

SocketListener::~SocketListener() { stop(); }

std::string SocketListener::address() const {
  if (!unixPath_.empty()) return UnixAddress{unixPath_}.toString();
  boost::system::error_code ec;
  const tcp::endpoint ip = ipEndpoint(acceptor_.local_endpoint(ec));
  return TcpAddress{ip.address().to_string(), ip.port()}.toString(); // [::1] bracketed
}

void SocketListener::stop() {
  // Closing from the io thread avoids racing a pending accept handler.
  std::promise<void> done;
  auto finished = done.get_future();
  asio::post(io_, [this, &done] {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    done.set_value();
  });
  if (EventPump* pump = inbox_.pump()) pump->runReady(); // else the next tick closes it
  if (finished.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
  }
  if (!unixPath_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(unixPath_, ignored);
    unixPath_.clear();
  }
}

void SocketListener::acceptNext() {
  if (!acceptor_.is_open()) return;
  acceptor_.async_accept([this](const boost::system::error_code& ec, SocketChannel::Socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (!ec) {
      std::string name = peerName(socket);
      auto channel = std::make_shared<SocketChannel>(nextChannelId(), std::move(socket),
                                                     std::move(name), inbox_, options_);
      inbox_.push(Event{Event::Kind::Connected, channel->id(), {}, {}, channel});
      channel->start();
    }
    acceptNext();
  });
}

// --- connector -------------------------------------------------------------------------------

namespace {
/// One attempt; the connected socket, or nullopt with `error` set.
std::optional<SocketChannel::Socket> connectOnce(asio::io_context& io, const std::string& address,
                                                 boost::system::error_code& error) {
  if (UnixAddress::matches(address)) {
    asio::local::stream_protocol::socket socket(io);
    socket.connect(UnixAddress::parse(address).path, error);
    if (error) return std::nullopt;
    return SocketChannel::Socket(std::move(socket));
  }
  const TcpAddress parsed = TcpAddress::parse(address);
  tcp::resolver resolver(io);
  auto endpoints = resolver.resolve(parsed.host, std::to_string(parsed.port), error);
  if (error) return std::nullopt;
  tcp::socket socket(io);
  asio::connect(socket, endpoints, error);
  if (error) return std::nullopt;
  return SocketChannel::Socket(std::move(socket));
}
} // namespace

std::shared_ptr<SocketChannel> connectSocket(asio::io_context& io, const std::string& address,
                                             Inbox& inbox, ChannelOptions options, double timeout) {
  const auto deadline = Inbox::Clock::now() + millis(timeout);
  std::string lastError = "no attempt made";
  do {
    boost::system::error_code ec;
    if (auto socket = connectOnce(io, address, ec)) {
      auto channel = std::make_shared<SocketChannel>(nextChannelId(), std::move(*socket),
                                                     "coupler at " + address, inbox, options);
      channel->start();
      return channel;
    }
    lastError = ec.message();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (Inbox::Clock::now() < deadline);
  throw PeerError("cannot reach the coupler at " + address + " within " +
                  std::to_string(static_cast<int>(timeout)) + " s (" + lastError +
                  "); is systole-coupler running for this scene?");
}

} // namespace systole::transport
