#include "MpiPortChannel.hpp"

#include "MpiEngine.hpp"
#include "../Error.hpp"

#include <cerrno>
#include <climits>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <future>

namespace systole::transport {

namespace {
double secondsSince(Inbox::Clock::time_point t) {
  return std::chrono::duration<double>(Inbox::Clock::now() - t).count();
}
} // namespace

MpiPortChannel::MpiPortChannel(ChannelId id, MPI_Comm intercomm, int peer, Inbox& inbox,
                               ChannelOptions options, bool initiator)
    : Channel(id), comm_(intercomm), peerRank_(peer), inbox_(inbox), options_(options),
      decoder_(options.maxPayload), initiator_(initiator) {
  MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
  setPeer("mpi-port peer");
  lastReceive_ = lastSend_ = Inbox::Clock::now();
}

void MpiPortChannel::send(const protocol::Frame& frame) { send(protocol::Frame(frame)); }

void MpiPortChannel::send(protocol::Frame&& frame) {
  if (frame.payload.size() > options_.maxPayload || frame.payload.size() > INT_MAX - protocol::kHeaderSize)
    throw protocol::ProtocolError(protocol::toString(frame.type) + " message to " + peer() + " has " +
                                  std::to_string(frame.payload.size()) +
                                  " bytes, over the frame limit of " +
                                  std::to_string(std::min<std::size_t>(options_.maxPayload, INT_MAX)) +
                                  "; raise coupler.max-frame-mib (at most 2047 over mpi-port)");
  std::lock_guard lock(mutex_);
  if (closing_ || !sendError_.empty()) return;
  startLocked(frame.type, std::move(frame.payload));
}

bool MpiPortChannel::startLocked(protocol::MessageType type, std::vector<std::uint8_t>&& payload) {
  inFlight_.push_back(PendingSend{});
  PendingSend& s = inFlight_.back(); // deque: stays in place while later sends are queued
  s.payload = std::move(payload);
  s.header = protocol::encodeHeader(type, s.payload.size(), sequence_++, options_.maxPayload);
  // Header and payload as one message, straight from their own buffers.
  MPI_Aint addresses[2];
  MPI_Get_address(s.header.data(), &addresses[0]);
  MPI_Get_address(s.payload.data(), &addresses[1]);
  int lengths[2] = {static_cast<int>(protocol::kHeaderSize), static_cast<int>(s.payload.size())};
  MPI_Datatype types[2] = {MPI_BYTE, MPI_BYTE};
  MPI_Datatype message;
  int rc = MPI_Type_create_struct(s.payload.empty() ? 1 : 2, lengths, addresses, types, &message);
  if (rc == MPI_SUCCESS) rc = MPI_Type_commit(&message);
  if (rc == MPI_SUCCESS) {
    rc = MPI_Isend(MPI_BOTTOM, 1, message, peerRank_, kFrameTag, comm_, &s.request);
    MPI_Type_free(&message); // freed when the send no longer needs it
  }
  if (rc != MPI_SUCCESS) {
    s.request = MPI_REQUEST_NULL;
    if (sendError_.empty()) sendError_ = "connection lost: MPI_Isend: " + mpiErrorText(rc);
    return false;
  }
  return true;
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
  deliver(Event{Event::Kind::Failed, id(), {}, message, nullptr});
}

void MpiPortChannel::deliver(Event event) {
  std::lock_guard lock(mutex_);
  if (!closing_) inbox_.push(std::move(event));
}

bool MpiPortChannel::progress() {
  if (done_) return false;
  bool busy = false;
  bool closing, drained;
  std::string error;
  {
    std::lock_guard lock(mutex_);
    closing = closing_;
    error = sendError_;
    // Heartbeat after send silence, as on TCP, so the peer's watchdog sees a live link. The
    // accepting end waits for the first frame: two ends that send their first messages at once
    // make Open MPI's TCP transport race two connects between them, which on a loaded machine
    // lost one ("connect() to ...:1029 failed", the link then silent until peer-timeout).
    if (error.empty() && !closing && inFlight_.empty() && (initiator_ || heard_) &&
        secondsSince(lastSend_) >= options_.heartbeat)
      startLocked(protocol::MessageType::Heartbeat, {});
    while (error.empty() && !inFlight_.empty()) {
      int complete = 0;
      const int rc = MPI_Test(&inFlight_.front().request, &complete, MPI_STATUS_IGNORE);
      if (rc != MPI_SUCCESS) {
        error = "connection lost: MPI_Test: " + mpiErrorText(rc);
        break;
      }
      if (!complete) break;
      inFlight_.pop_front();
      lastSend_ = Inbox::Clock::now();
      busy = true;
    }
    drained = inFlight_.empty();
    if (error.empty()) error = sendError_;
  }
  if (!error.empty()) {
    fail(error);
    return true;
  }
  if (closing && !drained) return busy; // delivers nothing more; waits for its sends to leave
  if (closing) {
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
    receive(status);
    if (done_) return true;
  }
  const double silent = secondsSince(lastReceive_);
  // Until the run started the handshake bound applies (coupler.connect-timeout): the coupler's
  // MPI_Comm_accept of another participant was measured to stall its heartbeats for over 3 s.
  const bool started = established_;
  const double limit = started ? options_.peerTimeout : std::max(options_.peerTimeout, options_.firstFrameTimeout);
  if (silent > limit)
    fail("no data or heartbeat for " + std::to_string(static_cast<int>(silent)) +
         (started ? " s (coupler.peer-timeout): the peer hangs or the link is cut"
                  : " s while the run was starting (coupler.connect-timeout): the peer hangs"));
  return busy;
}

void MpiPortChannel::receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  lastReceive_ = Inbox::Clock::now();
  heard_ = true;
  if (probed.MPI_TAG == kCloseTag || count < static_cast<int>(protocol::kHeaderSize)) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
    if (!check(MPI_Recv(bytes.data(), count, MPI_BYTE, peerRank_, probed.MPI_TAG, comm_, MPI_STATUS_IGNORE),
               "MPI_Recv"))
      return;
    if (probed.MPI_TAG == kCloseTag) {
      done_ = true;
      deliver(Event{Event::Kind::Closed, id(), {}, "closed the connection", nullptr});
      return;
    }
    fail("truncated frame: an MPI message of " + std::to_string(count) + " bytes, shorter than a header");
    return;
  }
  // Header and payload straight into their own buffers: the payload vector becomes the frame's.
  std::array<std::uint8_t, protocol::kHeaderSize> header{};
  std::vector<std::uint8_t> payload(static_cast<std::size_t>(count) - protocol::kHeaderSize);
  MPI_Aint addresses[2];
  MPI_Get_address(header.data(), &addresses[0]);
  MPI_Get_address(payload.data(), &addresses[1]);
  int lengths[2] = {static_cast<int>(protocol::kHeaderSize), static_cast<int>(payload.size())};
  MPI_Datatype types[2] = {MPI_BYTE, MPI_BYTE};
  MPI_Datatype message;
  int rc = MPI_Type_create_struct(payload.empty() ? 1 : 2, lengths, addresses, types, &message);
  if (rc == MPI_SUCCESS) rc = MPI_Type_commit(&message);
  if (rc == MPI_SUCCESS) {
    rc = MPI_Recv(MPI_BOTTOM, 1, message, peerRank_, probed.MPI_TAG, comm_, MPI_STATUS_IGNORE);
    MPI_Type_free(&message);
  }
  if (!check(rc, "MPI_Recv")) return;
  try {
    protocol::Frame frame = decoder_.take(header.data(), std::move(payload));
    if (frame.type != protocol::MessageType::Heartbeat)
      deliver(Event{Event::Kind::Frame, id(), std::move(frame), {}, nullptr});
  } catch (const protocol::ProtocolError& e) {
    fail(e.what());
  }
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
      auto channel = std::make_shared<MpiPortChannel>(nextChannelId(), intercomm, r, inbox_, options_, false);
      if (ranks > 1) channel->setPeer("mpi-port peer rank " + std::to_string(r));
      inbox_.push(Event{Event::Kind::Connected, channel->id(), {}, {}, channel});
      MpiEngine::instance().add(channel);
    }
  }
}

// --- connector -------------------------------------------------------------------------------

ConnectLock::ConnectLock(const std::string& path, double timeout) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd_ < 0) throw PeerError("cannot open " + path + " (the mpi-port connect lock): " + std::strerror(errno));
  const auto deadline = Inbox::Clock::now() + std::chrono::duration<double>(timeout);
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (Inbox::Clock::now() > deadline) {
      release();
      throw PeerError("another participant held " + path + " (it connects to the coupler over "
                      "mpi-port) for more than " + std::to_string(static_cast<int>(timeout)) +
                      " s (coupler.connect-timeout); is a stale participant of this run still alive?");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ConnectLock::release() {
  if (fd_ < 0) return;
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
  fd_ = -1;
}

std::shared_ptr<MpiPortChannel> connectMpiPort(const std::string& address, Inbox& inbox,
                                               ChannelOptions options, double timeout,
                                               MPI_Comm group, const std::string& lockPath,
                                               ConnectLock* lock) {
  const std::string port = MpiPortAddress::parse(address).port;
  MpiEngine& engine = MpiEngine::instance();
  const auto start = Inbox::Clock::now();
  int rank = 0;
  MPI_Comm_rank(group, &rank);
  // Rank 0 takes the lock; the other ranks wait for it inside the collective connect.
  if (!lockPath.empty() && rank == 0) {
    ConnectLock taken(lockPath, timeout);
    if (lock) *lock = std::move(taken);
  }
  timeout = std::max(1.0, timeout - secondsSince(start));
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
  auto channel = std::make_shared<MpiPortChannel>(nextChannelId(), r.comm, 0, inbox, options, true);
  channel->setPeer("coupler at " + address);
  engine.keep(new MPI_Comm(r.comm));
  engine.add(channel);
  return channel;
}

} // namespace systole::transport
