#include "MpiPortChannel.hpp"

#include "MpiEngine.hpp"
#include "TcpChannel.hpp"
#include "../Error.hpp"

#include <climits>
#include <future>

namespace systole::transport {

namespace {
double secondsSince(Inbox::Clock::time_point t) {
  return std::chrono::duration<double>(Inbox::Clock::now() - t).count();
}
} // namespace

MpiPortChannel::MpiPortChannel(ChannelId id, MPI_Comm intercomm, int peer, Inbox& inbox,
                               ChannelOptions options)
    : Channel(id), comm_(intercomm), peerRank_(peer), inbox_(inbox), options_(options),
      decoder_(options.maxPayload) {
  MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
  setPeer("mpi-port peer");
  lastReceive_ = lastSend_ = Inbox::Clock::now();
}

void MpiPortChannel::send(const protocol::Frame& frame) {
  if (frame.payload.size() > options_.maxPayload || frame.payload.size() > INT_MAX - protocol::kHeaderSize)
    throw protocol::ProtocolError(protocol::toString(frame.type) + " message to " + peer() + " has " +
                                  std::to_string(frame.payload.size()) +
                                  " bytes, over the frame limit of " +
                                  std::to_string(std::min<std::size_t>(options_.maxPayload, INT_MAX)) +
                                  "; raise coupler.max-frame-mib (at most 2047 over mpi-port)");
  std::lock_guard lock(mutex_);
  if (closing_) return;
  queued_.push_back(protocol::encodeFrame(frame, sequence_++, options_.maxPayload));
}

void MpiPortChannel::close() {
  std::lock_guard lock(mutex_);
  closing_ = true;
}

bool MpiPortChannel::check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return true;
  fail(std::string("connection lost: ") + what + ": " + mpiErrorText(rc));
  return false;
}

void MpiPortChannel::fail(const std::string& message) {
  if (done_) return;
  done_ = true;
  bool closing;
  {
    std::lock_guard lock(mutex_);
    closing = closing_;
  }
  if (!closing) inbox_.push(Event{Event::Kind::Failed, id(), {}, message, nullptr});
}

bool MpiPortChannel::progress() {
  if (done_) return false;
  bool busy = false;
  bool closing;
  {
    std::lock_guard lock(mutex_);
    closing = closing_;
    // Heartbeat after send silence, as on TCP, so the peer's watchdog sees a live link.
    if (!closing && queued_.empty() && inFlight_.empty() && secondsSince(lastSend_) >= options_.heartbeat)
      queued_.push_back(protocol::encodeFrame(protocol::Frame{protocol::MessageType::Heartbeat, {}},
                                              sequence_++));
    while (!queued_.empty()) {
      inFlight_.push_back(PendingSend{std::move(queued_.front()), MPI_REQUEST_NULL});
      queued_.pop_front();
      auto& s = inFlight_.back();
      if (!check(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, peerRank_, kFrameTag,
                           comm_, &s.request),
                 "MPI_Isend"))
        return true;
      busy = true;
    }
  }
  while (!inFlight_.empty()) {
    int complete = 0;
    if (!check(MPI_Test(&inFlight_.front().request, &complete, MPI_STATUS_IGNORE), "MPI_Test"))
      return true;
    if (!complete) break;
    inFlight_.pop_front();
    lastSend_ = Inbox::Clock::now();
    busy = true;
  }
  if (closing && inFlight_.empty()) {
    if (!closeSent_) {
      // Fire and forget: the peer may be gone already, and nothing waits for this request.
      MPI_Request request;
      static char none = 0;
      if (MPI_Isend(&none, 0, MPI_BYTE, peerRank_, kCloseTag, comm_, &request) == MPI_SUCCESS)
        MPI_Request_free(&request);
      closeSent_ = true;
    }
    done_ = true;
    return true;
  }
  int arrived = 0;
  MPI_Status status;
  if (!check(MPI_Iprobe(peerRank_, MPI_ANY_TAG, comm_, &arrived, &status), "MPI_Iprobe")) return true;
  if (arrived) {
    busy = true;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
    if (!check(MPI_Recv(bytes.data(), count, MPI_BYTE, peerRank_, status.MPI_TAG, comm_, MPI_STATUS_IGNORE),
               "MPI_Recv"))
      return true;
    lastReceive_ = Inbox::Clock::now();
    if (status.MPI_TAG == kCloseTag) {
      done_ = true;
      inbox_.push(Event{Event::Kind::Closed, id(), {}, "closed the connection", nullptr});
      return true;
    }
    try {
      decoder_.feed(bytes);
      while (auto frame = decoder_.next()) {
        if (frame->type == protocol::MessageType::Heartbeat) continue;
        inbox_.push(Event{Event::Kind::Frame, id(), std::move(*frame), {}, nullptr});
      }
      if (decoder_.pending() > 0) throw protocol::ProtocolError("truncated frame in one MPI message");
    } catch (const protocol::ProtocolError& e) {
      fail(e.what());
      return true;
    }
  }
  const double silent = secondsSince(lastReceive_);
  if (silent > options_.peerTimeout)
    fail("no data or heartbeat for " + std::to_string(static_cast<int>(silent)) +
         " s (coupler.peer-timeout): the peer hangs or the link is cut");
  return busy;
}

// --- listener --------------------------------------------------------------------------------

MpiPortListener::MpiPortListener(Inbox& inbox, ChannelOptions options, int expected)
    : inbox_(inbox), options_(options), owed_(expected) {
  MpiEngine::instance();
  char name[MPI_MAX_PORT_NAME] = {};
  const int rc = MPI_Open_port(MPI_INFO_NULL, name);
  if (rc != MPI_SUCCESS) throw PeerError("cannot open an MPI port: " + mpiErrorText(rc));
  port_ = name;
  thread_ = std::thread([this] { acceptLoop(); });
}

MpiPortListener::~MpiPortListener() { stop(); }

void MpiPortListener::expectAnother() {
  {
    std::lock_guard lock(mutex_);
    ++owed_;
  }
  wake_.notify_one();
}

void MpiPortListener::stop() {
  if (!thread_.joinable()) return;
  bool blocked;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    blocked = accepting_;
  }
  wake_.notify_one();
  if (blocked) {
    // MPI_Comm_accept cannot be interrupted: leave it, and tell shutdown not to finalise.
    MpiEngine::instance().markStuck();
    thread_.detach();
    return;
  }
  thread_.join();
  MPI_Close_port(port_.c_str());
}

void MpiPortListener::acceptLoop() {
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || owed_ > 0; });
      if (stopping_) return;
      accepting_ = true;
    }
    MPI_Comm intercomm = MPI_COMM_NULL;
    const int rc = MPI_Comm_accept(port_.c_str(), MPI_INFO_NULL, 0, MPI_COMM_SELF, &intercomm);
    {
      std::lock_guard lock(mutex_);
      accepting_ = false;
      if (stopping_) return;
    }
    if (rc != MPI_SUCCESS) {
      inbox_.push(Event{Event::Kind::Failed, 0, {}, "MPI_Comm_accept: " + mpiErrorText(rc), nullptr});
      return;
    }
    MPI_Comm_set_errhandler(intercomm, MPI_ERRORS_RETURN);
    MpiEngine::instance().keep(new MPI_Comm(intercomm));
    int ranks = 0;
    MPI_Comm_remote_size(intercomm, &ranks);
    {
      std::lock_guard lock(mutex_);
      owed_ -= ranks;
    }
    for (int r = 0; r < ranks; ++r) {
      auto channel = std::make_shared<MpiPortChannel>(nextChannelId(), intercomm, r, inbox_, options_);
      if (ranks > 1) channel->setPeer("mpi-port peer rank " + std::to_string(r));
      inbox_.push(Event{Event::Kind::Connected, channel->id(), {}, {}, channel});
      MpiEngine::instance().add(channel);
    }
  }
}

// --- connector -------------------------------------------------------------------------------

std::shared_ptr<MpiPortChannel> connectMpiPort(const std::string& address, Inbox& inbox,
                                               ChannelOptions options, double timeout,
                                               MPI_Comm group) {
  const std::string prefix = "mpi-port:";
  if (address.rfind(prefix, 0) != 0)
    throw ConfigError("address '" + address + "' is not an MPI port (expected mpi-port:NAME)");
  const std::string port = address.substr(prefix.size());
  MpiEngine& engine = MpiEngine::instance();
  struct Result {
    int rc = MPI_SUCCESS;
    MPI_Comm comm = MPI_COMM_NULL;
  };
  auto promise = std::make_shared<std::promise<Result>>();
  auto future = promise->get_future();
  MPI_Comm_set_errhandler(group, MPI_ERRORS_RETURN);
  std::thread([promise, port, group] {
    Result r;
    r.rc = MPI_Comm_connect(port.c_str(), MPI_INFO_NULL, 0, group, &r.comm);
    promise->set_value(r);
  }).detach();
  if (future.wait_for(std::chrono::duration<double>(timeout)) != std::future_status::ready) {
    engine.markStuck();
    throw PeerError("cannot reach the coupler at " + address + " within " +
                    std::to_string(static_cast<int>(timeout)) +
                    " s (coupler.connect-timeout): MPI_Comm_connect did not return; the coupler "
                    "and this participant must share one ompi-server (see OMPI_MCA_pmix_server_uri)");
  }
  const Result r = future.get();
  if (r.rc != MPI_SUCCESS)
    throw PeerError("cannot connect to the coupler at " + address + ": " + mpiErrorText(r.rc));
  auto channel = std::make_shared<MpiPortChannel>(nextChannelId(), r.comm, 0, inbox, options);
  channel->setPeer("coupler at " + address);
  engine.keep(new MPI_Comm(r.comm));
  engine.add(channel);
  return channel;
}

} // namespace systole::transport
