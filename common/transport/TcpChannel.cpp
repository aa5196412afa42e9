#include "TcpChannel.hpp"

#include "Address.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include <atomic>
#include <future>
#include <cmath>
#include <thread>

namespace systole::transport {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

ChannelId nextChannelId() {
  static std::atomic<ChannelId> next{1};
  return next++;
}

namespace {
std::string endpointName(const tcp::socket& socket) {
  boost::system::error_code ec;
  auto ep = socket.remote_endpoint(ec);
  return ec ? std::string("unknown peer") : ep.address().to_string() + ":" + std::to_string(ep.port());
}
std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}
} // namespace

TcpChannel::TcpChannel(ChannelId id, tcp::socket socket, Inbox& inbox, ChannelOptions options)
    : Channel(id), socket_(std::move(socket)), timer_(socket_.get_executor()), inbox_(inbox),
      options_(options), decoder_(options.maxPayload) {
  setPeer(endpointName(socket_));
  boost::system::error_code ignored;
  socket_.set_option(tcp::no_delay(true), ignored); // small control messages must not wait
  socket_.non_blocking(true, ignored);               // writeDirect must never block
  lastReceive_ = lastSend_ = Inbox::Clock::now();
}

void TcpChannel::start() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] {
    self->readMore();
    self->armTimer();
  });
}

void TcpChannel::send(const protocol::Frame& frame) { send(protocol::Frame(frame)); }

void TcpChannel::send(protocol::Frame&& frame) {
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

void TcpChannel::runOrPost(std::function<void()> work) {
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

void TcpChannel::close() {
  runOrPost([self = shared_from_this()] {
    if (self->done_) return;
    self->closing_ = true;
    if (!self->writing_) self->shutdown();
  });
}

void TcpChannel::readMore() {
  socket_.async_read_some(asio::buffer(readBuffer_),
                          [self = shared_from_this()](const boost::system::error_code& ec,
                                                      std::size_t n) { self->onRead(ec, n); });
}

void TcpChannel::onRead(const boost::system::error_code& ec, std::size_t n) {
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

std::array<asio::const_buffer, 2> TcpChannel::Outgoing::rest() const {
  const std::size_t inHeader = std::min(written, header.size());
  return {asio::buffer(header) + inHeader, asio::buffer(payload) + (written - inHeader)};
}

bool TcpChannel::writeDirect() {
  Outgoing& out = writeQueue_.front();
  boost::system::error_code ec;
  out.written += socket_.send(out.rest(), 0, ec); // non-blocking (see the constructor)
  if (ec && ec != asio::error::would_block && ec != asio::error::try_again)
    fail("send failed: " + ec.message());
  return out.written == out.header.size() + out.payload.size();
}

void TcpChannel::writeNext() {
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

void TcpChannel::armTimer() {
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

void TcpChannel::fail(const std::string& message) {
  if (done_) return;
  done_ = true;
  if (!closing_) inbox_.push(Event{Event::Kind::Failed, id(), {}, message, nullptr});
  shutdown();
}

void TcpChannel::shutdown() {
  done_ = true;
  boost::system::error_code ignored;
  timer_.cancel();
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

// --- listener --------------------------------------------------------------------------------

TcpListener::TcpListener(asio::io_context& io, const std::string& address, Inbox& inbox,
                         ChannelOptions options)
    : io_(io), acceptor_(io), inbox_(inbox), options_(options) {
  const TcpAddress parsed = TcpAddress::parse(address);
  host_ = parsed.host;
  boost::system::error_code ec;
  tcp::resolver resolver(io);
  auto endpoints = resolver.resolve(parsed.host, std::to_string(parsed.port), ec);
  if (ec || endpoints.empty())
    throw PeerError("cannot resolve listen address " + address + ": " + ec.message());
  const tcp::endpoint endpoint = *endpoints.begin();
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw PeerError("cannot listen on " + address + ": " + ec.message() +
                    " (is another coupler using the port? use port 0 for any free port)");
  asio::post(io_, [this] { acceptNext(); });
}

TcpListener::~TcpListener() { stop(); }

std::string TcpListener::address() const {
  boost::system::error_code ec;
  auto ep = acceptor_.local_endpoint(ec);
  return "tcp://" + ep.address().to_string() + ":" + std::to_string(ep.port());
}

void TcpListener::stop() {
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
}

void TcpListener::acceptNext() {
  if (!acceptor_.is_open()) return;
  acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (!ec) {
      auto channel = std::make_shared<TcpChannel>(nextChannelId(), std::move(socket), inbox_,
                                                  options_);
      inbox_.push(Event{Event::Kind::Connected, channel->id(), {}, {}, channel});
      channel->start();
    }
    acceptNext();
  });
}

// --- connector -------------------------------------------------------------------------------

std::shared_ptr<TcpChannel> connectTcp(asio::io_context& io, const std::string& address,
                                       Inbox& inbox, ChannelOptions options, double timeout) {
  const TcpAddress parsed = TcpAddress::parse(address);
  const auto deadline = Inbox::Clock::now() + millis(timeout);
  std::string lastError = "no attempt made";
  do {
    boost::system::error_code ec;
    tcp::resolver resolver(io);
    auto endpoints = resolver.resolve(parsed.host, std::to_string(parsed.port), ec);
    if (!ec) {
      tcp::socket socket(io);
      asio::connect(socket, endpoints, ec);
      if (!ec) {
        auto channel = std::make_shared<TcpChannel>(nextChannelId(), std::move(socket), inbox,
                                                    options);
        channel->setPeer("coupler at " + address);
        channel->start();
        return channel;
      }
    }
    lastError = ec.message();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (Inbox::Clock::now() < deadline);
  throw PeerError("cannot reach the coupler at " + address + " within " +
                  std::to_string(static_cast<int>(timeout)) + " s (" + lastError +
                  "); is systole-coupler running for this scene?");
}

} // namespace systole::transport
