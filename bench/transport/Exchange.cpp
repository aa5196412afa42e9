#include "Exchange.hpp"

#include "common/protocol/Messages.hpp"
#include "common/transport/Address.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/MpiEngine.hpp"
#include "common/transport/MpiPortChannel.hpp"
#include "common/transport/SocketChannel.hpp"

#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <algorithm>
#include <barrier>
#include <cstring>
#include <filesystem>
#include <map>
#include <type_traits>
#include <unistd.h>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace systole::bench {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

protocol::DataBlock block(std::size_t vertices) {
  protocol::DataBlock b{"Mesh", "Displacement", 3, std::vector<double>(3 * vertices)};
  for (std::size_t i = 0; i < b.values.size(); ++i) b.values[i] = 1e-3 * static_cast<double>(i);
  return b;
}

/// Any free port on the loopback interface.
const std::string kLoopback = transport::TcpAddress{"127.0.0.1", 0}.toString();

transport::Event next(transport::Inbox& inbox) {
  auto e = inbox.pop(Clock::now() + std::chrono::seconds(60));
  if (!e || e->kind != transport::Event::Kind::Frame)
    throw std::runtime_error("bench: exchange failed: " + (e ? e->message : std::string("timeout")));
  return std::move(*e);
}

/// The coupler end: answer every Advance with a Step carrying the same values, like a coupler
/// whose mapping is the identity. Stops at Finalize.
void echo(transport::Inbox& inbox, transport::Channel& channel) {
  while (true) {
    transport::Event e = next(inbox);
    if (e.frame.type == protocol::MessageType::Finalize) return;
    protocol::Advance advance = protocol::decodeAdvance(e.frame);
    protocol::Step step;
    step.window = advance.window;
    step.data = std::move(advance.data);
    channel.send(protocol::encode(step));
  }
}

/// The participant end: `repeat` timed Advance/Step round trips.
double exchange(transport::Inbox& inbox, transport::Channel& channel, std::size_t vertices, int repeat) {
  std::vector<double> times;
  const protocol::DataBlock data = block(vertices);
  for (int k = 0; k < repeat + 1; ++k) {
    const auto start = Clock::now();
    protocol::Advance advance;
    advance.window = k;
    advance.data.push_back(data);
    channel.send(protocol::encode(advance));
    protocol::Step step = protocol::decodeStep(next(inbox).frame);
    if (step.data.size() != 1 || step.data[0].values.size() != data.values.size())
      throw std::runtime_error("bench: wrong echo");
    if (k > 0) times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  channel.send(protocol::encodeEmpty(protocol::MessageType::Finalize));
  return median(times);
}

/// A plain blocking socket ping-pong of `bytes` there and back; seconds, median of `repeat`.
template <typename Protocol>
double rawPingPong(const typename Protocol::endpoint& where, std::size_t bytes, int repeat) {
  asio::io_context io;
  typename Protocol::acceptor acceptor(io, where);
  const auto noDelay = [](typename Protocol::socket& s) {
    if constexpr (std::is_same_v<Protocol, tcp>) s.set_option(tcp::no_delay(true));
  };
  std::thread server([&] {
    typename Protocol::socket s = acceptor.accept();
    noDelay(s);
    std::vector<char> buffer(bytes);
    for (int k = 0; k < repeat + 1; ++k) {
      asio::read(s, asio::buffer(buffer));
      asio::write(s, asio::buffer(buffer));
    }
  });
  typename Protocol::socket c(io);
  c.connect(acceptor.local_endpoint());
  noDelay(c);
  std::vector<char> buffer(bytes, 1);
  std::vector<double> times;
  for (int k = 0; k < repeat + 1; ++k) {
    const auto start = Clock::now();
    asio::write(c, asio::buffer(buffer));
    asio::read(c, asio::buffer(buffer));
    if (k > 0) times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  server.join();
  return median(times);
}

} // namespace

Timing timeSocket(const std::string& kind, std::size_t vertices, int repeat) {
  Timing t;
  const std::size_t bytes = 3 * vertices * sizeof(double);
  const std::string path = kind == "unix" ? (std::filesystem::temp_directory_path() /
                                              ("systole-bench-" + std::to_string(::getpid()) + ".sock"))
                                                 .string()
                                           : std::string();
  if (kind == "unix") {
    std::filesystem::remove(path);
    t.raw = rawPingPong<asio::local::stream_protocol>(path, bytes, repeat);
    std::filesystem::remove(path); // the channel's listener below binds the same path
  } else {
    t.raw = rawPingPong<tcp>(tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0), bytes, repeat);
  }
  { // the coupling channel: frames, encode/decode, an IoThread per end (as in two processes)
    transport::ChannelOptions options;
    transport::Inbox couplerInbox, participantInbox;
    transport::IoThread couplerIo(couplerInbox), participantIo(participantInbox);
    transport::SocketListener listener(couplerIo.context(),
                                       kind == "unix" ? transport::UnixAddress{path}.toString() : kLoopback,
                                       couplerInbox, options);
    auto channel = transport::connectSocket(participantIo.context(), listener.address(), participantInbox,
                                            options, 10);
    auto connected = couplerInbox.pop(Clock::now() + std::chrono::seconds(10));
    if (!connected || !connected->channel) throw std::runtime_error("bench: no " + kind + " connection");
    std::thread coupler([&] { echo(couplerInbox, *connected->channel); });
    t.coupler = exchange(participantInbox, *channel, vertices, repeat);
    coupler.join();
    channel->close();
    connected->channel->close();
    listener.stop();
  }
  return t;
}

namespace {

/// The coupler end of "each rank talks": joins the two ranks' halves in rank order and answers
/// each rank with its half of the whole, as ParticipantHub does. Returns when both finalized.
void echoHalves(transport::Inbox& inbox, const std::vector<std::shared_ptr<transport::Channel>>& accepted,
                const std::size_t (&half)[2]) {
  // Which accepted channel is rank 0 is decided by connection order: rank 0 connected first.
  std::map<transport::ChannelId, int> rankOf{{accepted[0]->id(), 0}, {accepted[1]->id(), 1}};
  int finished = 0;
  while (finished < 2) {
    protocol::Advance parts[2];
    int got = 0;
    while (got < 2) {
      transport::Event e = next(inbox);
      if (e.frame.type == protocol::MessageType::Finalize) {
        if (++finished == 2) return;
        continue;
      }
      parts[rankOf.at(e.id)] = protocol::decodeAdvance(e.frame);
      ++got;
    }
    protocol::DataBlock whole = std::move(parts[0].data[0]);
    whole.values.insert(whole.values.end(), parts[1].data[0].values.begin(), parts[1].data[0].values.end());
    for (int r = 0; r < 2; ++r) {
      protocol::Step step;
      step.window = parts[0].window;
      const std::size_t first = r == 0 ? 0 : 3 * half[0];
      step.data.push_back(protocol::DataBlock{whole.mesh, whole.data, 3, {}});
      step.data[0].values.assign(whole.values.begin() + static_cast<std::ptrdiff_t>(first),
                                 whole.values.begin() + static_cast<std::ptrdiff_t>(first + 3 * half[r]));
      accepted[r]->send(protocol::encode(step));
    }
  }
}

/// The participant's two ranks of timeTwoRanks and what joins them.
struct TwoRanks {
  std::size_t half[2];
  bool gather;
  int repeat;
  transport::Channel* channel[2]; ///< to the coupler (rank 1's is null when rank 0 gathers)
  transport::Inbox* inbox[2];
  tcp::socket* raw[2];            ///< gather: rank 1's plain socket to rank 0 and rank 0's end
  std::barrier<>& sync;           ///< every round starts and ends together with the timer

  /// Rank r's rounds: one exchange each, between the round's two barriers.
  void run(int r) {
    protocol::DataBlock mine = block(half[r]);
    std::vector<double> other(3 * half[1]);
    for (int k = 0; k < repeat + 1; ++k) {
      sync.arrive_and_wait(); // start
      if (gather && r == 1) {
        asio::write(*raw[1], asio::buffer(mine.values));
        asio::read(*raw[1], asio::buffer(mine.values));
      } else {
        protocol::Advance advance;
        advance.window = k;
        advance.data.push_back(mine);
        if (gather) { // rank 0: its half and rank 1's, one message
          asio::read(*raw[0], asio::buffer(other));
          advance.data[0].values.insert(advance.data[0].values.end(), other.begin(), other.end());
        }
        channel[r]->send(protocol::encode(advance));
        protocol::Step step = protocol::decodeStep(next(*inbox[r]).frame);
        if (gather) {
          std::memcpy(other.data(), step.data[0].values.data() + 3 * half[0], other.size() * sizeof(double));
          asio::write(*raw[0], asio::buffer(other));
        }
      }
      sync.arrive_and_wait(); // done
    }
    if (r == 0 || !gather) channel[r]->send(protocol::encodeEmpty(protocol::MessageType::Finalize));
  }
};

} // namespace

double timeTwoRanks(std::size_t vertices, int repeat, bool gather) {
  transport::ChannelOptions options;
  transport::Inbox couplerInbox, inbox0, inbox1;
  transport::IoThread couplerIo(couplerInbox), io0(inbox0), io1(inbox1);
  transport::SocketListener listener(couplerIo.context(), kLoopback, couplerInbox, options);
  auto c0 = transport::connectSocket(io0.context(), listener.address(), inbox0, options, 10);
  std::shared_ptr<transport::SocketChannel> c1;
  if (!gather) c1 = transport::connectSocket(io1.context(), listener.address(), inbox1, options, 10);
  std::vector<std::shared_ptr<transport::Channel>> accepted;
  for (int k = 0; k < (gather ? 1 : 2); ++k) {
    auto e = couplerInbox.pop(Clock::now() + std::chrono::seconds(10));
    if (!e || !e->channel) throw std::runtime_error("bench: no TCP connection");
    accepted.push_back(e->channel);
  }
  // Rank 1's plain socket to rank 0 (the gather / scatter), standing in for MPI between ranks.
  asio::io_context rawIo;
  tcp::acceptor acceptor(rawIo, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  tcp::socket raw1(rawIo), raw0(rawIo);
  if (gather) {
    raw1.connect(acceptor.local_endpoint());
    raw0 = acceptor.accept();
    raw0.set_option(tcp::no_delay(true));
    raw1.set_option(tcp::no_delay(true));
  }
  std::barrier sync(3);
  TwoRanks ranks{{vertices / 2, vertices - vertices / 2}, gather, repeat, {c0.get(), c1.get()},
                 {&inbox0, &inbox1}, {&raw0, &raw1}, sync};
  std::thread coupler = gather ? std::thread([&] { echo(couplerInbox, *accepted[0]); })
                               : std::thread([&] { echoHalves(couplerInbox, accepted, ranks.half); });
  std::thread r0([&] { ranks.run(0); }), r1([&] { ranks.run(1); });
  std::vector<double> times;
  for (int k = 0; k < repeat + 1; ++k) {
    sync.arrive_and_wait();
    const auto start = Clock::now();
    sync.arrive_and_wait();
    if (k > 0) times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  r0.join();
  r1.join();
  coupler.join();
  c0->close();
  if (c1) c1->close();
  for (auto& a : accepted) a->close();
  listener.stop();
  return median(times);
}

Timing timeMpi(std::size_t vertices, int repeat) {
  transport::MpiEngine::instance(); // MPI at MULTIPLE, before any MPI call
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const int bytes = static_cast<int>(3 * vertices * sizeof(double));
  Timing t;
  { // raw: plain MPI_Send/MPI_Recv ping-pong
    std::vector<char> buffer(static_cast<std::size_t>(bytes), 1);
    std::vector<double> times;
    MPI_Barrier(MPI_COMM_WORLD);
    for (int k = 0; k < repeat + 1; ++k) {
      const auto start = Clock::now();
      if (rank == 1) {
        MPI_Send(buffer.data(), bytes, MPI_BYTE, 0, 1, MPI_COMM_WORLD);
        MPI_Recv(buffer.data(), bytes, MPI_BYTE, 0, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else {
        MPI_Recv(buffer.data(), bytes, MPI_BYTE, 1, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buffer.data(), bytes, MPI_BYTE, 1, 1, MPI_COMM_WORLD);
      }
      if (k > 0) times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    t.raw = median(times);
  }
  { // the coupling channel over a port (accept on rank 0, connect on rank 1)
    transport::ChannelOptions options;
    transport::Inbox inbox;
    char port[MPI_MAX_PORT_NAME] = {};
    if (rank == 0) {
      transport::MpiPortListener listener(inbox, options, 1);
      const std::string address = listener.address();
      std::snprintf(port, sizeof port, "%s", address.c_str());
      MPI_Send(port, MPI_MAX_PORT_NAME, MPI_CHAR, 1, 2, MPI_COMM_WORLD);
      auto connected = inbox.pop(Clock::now() + std::chrono::seconds(30));
      if (!connected || !connected->channel) throw std::runtime_error("bench: no MPI connection");
      echo(inbox, *connected->channel);
      connected->channel->close();
      listener.stop();
    } else {
      MPI_Recv(port, MPI_MAX_PORT_NAME, MPI_CHAR, 0, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      auto channel = transport::connectMpiPort(port, inbox, options, 30);
      t.coupler = exchange(inbox, *channel, vertices, repeat);
      channel->close();
    }
  }
  if (rank == 0) t = Timing{};
  return t;
}

} // namespace systole::bench
