// Socket channels (TCP and Unix-domain) and the thread that runs their handlers: frames arrive
// whole and in order when the waiting thread runs the handlers itself; heartbeats and the watchdog
// go on while nobody waits; a silent or closed peer is reported; an event from another thread ends
// a wait at once; bad unix: addresses are named.
#include "common/protocol/Messages.hpp"
#include "common/transport/Address.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/SocketChannel.hpp"

#include <boost/asio/connect.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <thread>
#include <unistd.h>

using namespace systole;
using namespace systole::transport;
using namespace std::chrono_literals;
using Kind = Event::Kind;

namespace {
Inbox::Clock::time_point in(std::chrono::milliseconds ms) { return Inbox::Clock::now() + ms; }

/// A listen address of `kind` ("tcp" or "unix") no other test process uses.
std::string listenAddress(const std::string& kind) {
  if (kind == "tcp") return "tcp://127.0.0.1:0";
  static int count = 0;
  return "unix:" + (std::filesystem::temp_directory_path() /
                    ("systole-test-" + std::to_string(::getpid()) + "-" + std::to_string(++count) + ".sock"))
                       .string();
}

/// Two ends in this process, each with its own Inbox and IoThread as in two processes.
struct Link {
  explicit Link(const std::string& kind = "tcp", ChannelOptions options = {})
      : listenerIo(listenerInbox), connectorIo(connectorInbox),
        listener(listenerIo.context(), listenAddress(kind), listenerInbox, options) {
    connector = connectSocket(connectorIo.context(), listener.address(), connectorInbox, options, 5);
    auto connected = listenerInbox.pop(in(5000ms));
    REQUIRE(connected);
    REQUIRE(connected->kind == Kind::Connected);
    accepted = connected->channel;
  }
  ~Link() { // else the IoThreads wait their 2 s for the channels to flush
    connector->close();
    accepted->close();
  }
  Inbox listenerInbox, connectorInbox;
  IoThread listenerIo, connectorIo;
  SocketListener listener;
  std::shared_ptr<Channel> connector, accepted;
};

protocol::Frame numbered(std::uint8_t k, std::size_t bytes) {
  return protocol::Frame{protocol::MessageType::Advance, std::vector<std::uint8_t>(bytes, k)};
}
} // namespace

TEST_CASE("socket: request and answer frames arrive whole and in order, small and large", "[tcp]") {
  const std::string kind = GENERATE(as<std::string>{}, "tcp", "unix");
  INFO(kind);
  Link link(kind);
  for (std::size_t bytes : {std::size_t(0), std::size_t(10), std::size_t(3 << 20)}) {
    for (std::uint8_t k = 0; k < 20; ++k) {
      link.connector->send(numbered(k, bytes));
      auto request = link.listenerInbox.pop(in(5000ms));
      REQUIRE(request);
      REQUIRE(request->kind == Kind::Frame);
      CHECK(request->frame.payload == std::vector<std::uint8_t>(bytes, k));
      link.accepted->send(numbered(static_cast<std::uint8_t>(k + 1), bytes));
      auto answer = link.connectorInbox.pop(in(5000ms));
      REQUIRE(answer);
      REQUIRE(answer->kind == Kind::Frame);
      CHECK(answer->frame.payload == std::vector<std::uint8_t>(bytes, k + 1));
    }
  }
  // A burst, sent before the other side reads any: same order out.
  for (std::uint8_t k = 0; k < 10; ++k) link.connector->send(numbered(k, std::size_t(1) << (k * 2)));
  for (std::uint8_t k = 0; k < 10; ++k) {
    auto frame = link.listenerInbox.pop(in(5000ms));
    REQUIRE(frame);
    REQUIRE(frame->kind == Kind::Frame);
    CHECK(frame->frame.payload == std::vector<std::uint8_t>(std::size_t(1) << (k * 2), k));
  }
}

TEST_CASE("socket: frames sent from two threads at once arrive whole, each thread's in order", "[tcp]") {
  // One thread may write its frame directly while the other holds the handlers' turn and must
  // post: neither may overtake its own earlier frames. Every fifth frame exceeds the socket buffer,
  // so some writes finish from the handlers.
  const std::string kind = GENERATE(as<std::string>{}, "tcp", "unix");
  INFO(kind);
  Link link(kind);
  constexpr int kFrames = 300;
  const auto payload = [](std::uint8_t thread, int k) {
    std::vector<std::uint8_t> bytes(k % 5 == 0 ? std::size_t(3) << 18 : 3 + std::size_t(k % 7), thread);
    bytes[1] = static_cast<std::uint8_t>(k & 0xff);
    bytes[2] = static_cast<std::uint8_t>(k >> 8);
    return bytes;
  };
  std::vector<std::thread> senders;
  for (std::uint8_t thread : {std::uint8_t(1), std::uint8_t(2)})
    senders.emplace_back([&, thread] {
      for (int k = 0; k < kFrames; ++k)
        link.connector->send(protocol::Frame{protocol::MessageType::Advance, payload(thread, k)});
    });
  int next[3] = {0, 0, 0};
  for (int received = 0; received < 2 * kFrames; ++received) {
    auto frame = link.listenerInbox.pop(in(10000ms));
    REQUIRE(frame);
    REQUIRE(frame->kind == Kind::Frame);
    const auto& bytes = frame->frame.payload;
    REQUIRE(bytes.size() >= 3);
    const std::uint8_t thread = bytes[0];
    REQUIRE((thread == 1 || thread == 2));
    REQUIRE(bytes == payload(thread, next[thread])); // whole, and the next of its thread
    ++next[thread];
  }
  for (auto& s : senders) s.join();
  CHECK(next[1] == kFrames);
  CHECK(next[2] == kFrames);
}

TEST_CASE("tcp: a frame sent with no wait after it leaves at once (the sending thread writes it)",
          "[tcp]") {
  Link link;
  auto sent = Inbox::Clock::now();
  link.connector->send(numbered(7, 100)); // this side never waits on its inbox
  auto frame = link.listenerInbox.pop(in(2000ms));
  REQUIRE(frame);
  CHECK(frame->kind == Kind::Frame);
  CHECK(Inbox::Clock::now() - sent < 200ms);
}

TEST_CASE("tcp: heartbeats keep an idle link alive while neither side waits", "[tcp]") {
  ChannelOptions options;
  options.heartbeat = 0.05;
  options.peerTimeout = 0.4;
  Link link("tcp", options);
  std::this_thread::sleep_for(1500ms); // both "solvers" compute: nobody pops for 3 peer-timeouts
  for (Inbox* inbox : {&link.listenerInbox, &link.connectorInbox}) {
    auto event = inbox->pop(in(100ms));
    CHECK_FALSE(event); // no Failed: the heartbeats flowed and were read meanwhile
  }
  link.connector->send(numbered(1, 10));
  auto frame = link.listenerInbox.pop(in(2000ms));
  REQUIRE(frame);
  CHECK(frame->kind == Kind::Frame);
}

TEST_CASE("tcp: a peer that stops sending is reported within peer-timeout", "[tcp]") {
  ChannelOptions options;
  options.heartbeat = 0.05;
  options.peerTimeout = 0.5;
  Inbox inbox;
  IoThread io(inbox);
  SocketListener listener(io.context(), "tcp://127.0.0.1:0", inbox, options);
  // A raw socket: connected, but never a byte (a frozen process).
  boost::asio::io_context rawIo;
  boost::asio::ip::tcp::socket silent(rawIo);
  const auto address = TcpAddress::parse(listener.address());
  silent.connect({boost::asio::ip::make_address(address.host), address.port});
  const auto start = Inbox::Clock::now();
  auto connected = inbox.pop(in(5000ms));
  REQUIRE(connected);
  REQUIRE(connected->kind == Kind::Connected);
  auto lost = inbox.pop(in(5000ms));
  const double after = std::chrono::duration<double>(Inbox::Clock::now() - start).count();
  REQUIRE(lost);
  CHECK(lost->kind == Kind::Failed);
  CHECK_THAT(lost->message, Catch::Contains("no data or heartbeat"));
  CHECK(after >= options.peerTimeout);
  CHECK(after < options.peerTimeout + 1.0);
}

TEST_CASE("socket: a peer that closes is reported as Closed", "[tcp]") {
  const std::string kind = GENERATE(as<std::string>{}, "tcp", "unix");
  INFO(kind);
  Link link(kind);
  link.connector->close();
  auto event = link.listenerInbox.pop(in(5000ms));
  REQUIRE(event);
  CHECK(event->kind == Kind::Closed);
}

TEST_CASE("an event pushed by another thread ends a wait that runs the handlers", "[tcp]") {
  Inbox inbox;
  IoThread io(inbox);
  std::thread other([&] {
    std::this_thread::sleep_for(100ms);
    inbox.push(Event{Kind::Failed, 42, {}, "from elsewhere", nullptr});
  });
  const auto start = Inbox::Clock::now();
  auto event = inbox.pop(in(10000ms));
  other.join();
  REQUIRE(event);
  CHECK(event->id == 42);
  CHECK(Inbox::Clock::now() - start < 5000ms);
}

TEST_CASE("unix: the socket file is removed when the listener stops; bad paths are named",
          "[tcp]") {
  const std::string address = listenAddress("unix");
  const std::string path = UnixAddress::parse(address).path;
  {
    Inbox inbox;
    IoThread io(inbox);
    SocketListener listener(io.context(), address, inbox, {});
    CHECK(listener.address() == address);
    CHECK(std::filesystem::exists(path));
    auto channel = connectSocket(io.context(), address, inbox, {}, 5);
    channel->close();
  }
  CHECK_FALSE(std::filesystem::exists(path));
  const std::string deep = "unix:/tmp/" + std::string(120, 'd') + "/coupler.sock";
  CHECK_THROWS_WITH(UnixAddress::parse(deep), Catch::Contains("characters, over the 107") &&
                                                  Catch::Contains("use a shorter output.dir"));
  CHECK_THROWS_WITH(UnixAddress::parse("unix:"), Catch::Contains("no path"));
  Inbox inbox;
  IoThread io(inbox);
  CHECK_THROWS_WITH(SocketListener(io.context(), "unix:/nonexistent-dir/coupler.sock", inbox, {}),
                    Catch::Contains("cannot listen on unix:/nonexistent-dir/coupler.sock"));
  CHECK_THROWS_WITH(connectSocket(io.context(), "unix:/nonexistent-dir/coupler.sock", inbox, {}, 0.3),
                    Catch::Contains("cannot reach the coupler at unix:/nonexistent-dir/coupler.sock"));
}

TEST_CASE("TcpAddress: names, IPv4 and bracketed IPv6 hosts; one message per malformed part") {
  const auto v6 = TcpAddress::parse("tcp://[::1]:7000");
  CHECK(v6.host == "::1");
  CHECK(v6.port == 7000);
  CHECK(v6.toString() == "tcp://[::1]:7000");
  CHECK(TcpAddress::parse(v6.toString()).host == "::1");
  CHECK(TcpAddress::parse("tcp://node-3.lab:0").host == "node-3.lab");
  CHECK(TcpAddress::parse("tcp://10.0.0.2:65535").toString() == "tcp://10.0.0.2:65535");
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://ho st:1"), Catch::Contains("host 'ho st'"));
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://[zz::1]:1"), Catch::Contains("'zz::1' is not an IPv6 address"));
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://::1:1"), Catch::Contains("in brackets"));
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://host:http"), Catch::Contains("port 'http'"));
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://host:"), Catch::Contains("port ''"));
  CHECK_THROWS_WITH(TcpAddress::parse("tcp://:1"), Catch::Contains("no host or port"));
  CHECK_THROWS_WITH(TcpAddress::parse("udp://host:1"), Catch::Contains("unknown scheme"));
}
