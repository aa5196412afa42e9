#include "systole/Participant.hpp"

#include "CouplerAddress.hpp"
#include "coupler/config/ChannelOptions.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/protocol/Messages.hpp"
#include "common/transport/Address.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/BufferMemory.hpp"
#include "common/transport/MpiEngine.hpp"
#include "common/transport/MpiPortChannel.hpp"
#include "common/transport/OmpiServer.hpp"
#include "common/transport/SocketChannel.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>

namespace systole {

namespace {
enum class State { Defining, Running, Finished, Finalized, Failed };

const char* stateName(State s) {
  switch (s) {
  case State::Defining: return "before initialize()";
  case State::Running: return "while coupling";
  case State::Finished: return "after coupling ended (isCouplingOngoing() is false)";
  case State::Finalized: return "after finalize()";
  case State::Failed: return "after an earlier error ended the run";
  }
  return "?";
}

struct LocalMesh {
  std::vector<double> coordinates;
  std::vector<std::int32_t> triangles, quads, edges;
  std::size_t vertices() const { return coordinates.size() / 3; }
};

struct Buffer {
  int dimension = 1;
  std::vector<double> values;
};

using Key = std::pair<std::string, std::string>; // mesh, data
} // namespace

class Participant::Impl {
public:
  Impl(std::string_view name, std::string_view scenePath, int rank, int size)
      : name_(name), scene_(config::loadScene(std::string(scenePath))), rank_(rank), size_(size) {
    log::setTag(name_);
    const config::ParticipantSettings* self = scene_.findParticipant(name_);
    if (!self) {
      std::string names;
      for (const auto& n : scene_.participantOrder) names += (names.empty() ? "" : ", ") + n;
      throw ConfigError(scene_.file + ": participant '" + name_ + "' is not in the scene (it has: " +
                        names + ")");
    }
    if (size != self->ranks || rank < 0 || rank >= size)
      throw ConfigError("participant '" + name_ + "': started as rank " + std::to_string(rank) +
                        " of " + std::to_string(size) + ", but " + scene_.file + " gives it " +
                        std::to_string(self->ranks) + " rank(s) (participants." + name_ +
                        ".ranks); start it with mpirun -np " + std::to_string(self->ranks) +
                        " or use `systole run`");
    if (size > 1) log::setTag(name_ + ":" + std::to_string(rank));
    for (const auto& m : self->meshes) meshes_[m];
    for (const auto& e : scene_.coupling.exchanges) {
      if (e.from == name_) writes_[{e.fromMesh, e.data}].dimension = e.dimension;
      if (e.to == name_) reads_[{e.toMesh, e.readData}].dimension = e.readDimension;
      if (e.from == name_ && e.initialize) initialWrites_ = true;
    }
  }

  ~Impl() {
    if (channel_ && (state_ == State::Running || state_ == State::Finished)) {
      // The solver left without finalize() (an exception, an early return): say so, so the
      // coupler's message names the cause instead of a bare disconnect.
      channel_->send(protocol::encode(protocol::Abort{"stopped before finalize() (the solver ended early)"}));
      channel_->close();
    } else if (channel_) {
      channel_->close();
    }
    // mpi-port: flush, then finalise MPI if the adapter initialised it (bounded, see MpiEngine).
    transport::MpiEngine::shutdown(state_ == State::Finalized ? 0 : 1);
  }

  void require(State expected, const char* call) const {
    if (state_ == expected) return;
    throw Error(std::string(call) + " called " + stateName(state_) + "; it is only valid " +
                stateName(expected));
  }

  LocalMesh& mesh(std::string_view name, const char* call) {
    auto it = meshes_.find(std::string(name));
    if (it == meshes_.end()) throw Error(std::string(call) + ": participant '" + name_ +
                                         "' has no mesh '" + std::string(name) + "'" + meshList());
    return it->second;
  }
  const LocalMesh& mesh(std::string_view name, const char* call) const {
    return const_cast<Impl*>(this)->mesh(name, call);
  }
  std::string meshList() const {
    std::string list;
    for (const auto& [n, m] : meshes_) list += (list.empty() ? "" : ", ") + n;
    return " (its meshes: " + list + ")";
  }

  Buffer& buffer(std::map<Key, Buffer>& map, std::string_view meshName, std::string_view data,
                 const char* call, const char* verb) const {
    auto it = map.find({std::string(meshName), std::string(data)});
    if (it == map.end())
      throw Error(std::string(call) + ": participant '" + name_ + "' does not " + verb + " '" +
                  std::string(data) + "' on mesh '" + std::string(meshName) +
                  "' according to coupling.exchange of " + scene_.file);
    return it->second;
  }

  void checkIds(const LocalMesh& m, std::span<const VertexID> ids, std::string_view meshName,
                const char* call) const {
    for (VertexID id : ids)
      if (id < 0 || static_cast<std::size_t>(id) >= m.vertices())
        throw Error(std::string(call) + ": vertex id " + std::to_string(id) + " is not on mesh '" +
                    std::string(meshName) + "' (it has " + std::to_string(m.vertices()) + " vertices)");
  }

  /// setMeshEdges() and setMeshEdge(), `call` naming the one the solver made.
  void addEdges(std::string_view meshName, std::span<const VertexID> ids, const char* call) {
    require(State::Defining, call);
    LocalMesh& m = mesh(meshName, call);
    if (ids.size() % 2 != 0) // only setMeshEdges() can pass an odd count
      throw Error("setMeshEdges(" + std::string(meshName) + "): " + std::to_string(ids.size()) +
                  " ids is not a multiple of 2 (2 ids per edge)");
    checkIds(m, ids, meshName, call);
    m.edges.insert(m.edges.end(), ids.begin(), ids.end());
  }

  // --- connection ---------------------------------------------------------------------------
  protocol::Frame awaitFrame() {
    while (true) {
      auto event = inbox_.pop(transport::Inbox::Clock::now() + std::chrono::seconds(1));
      if (!event) continue; // the channel's heartbeat watchdog bounds this wait
      using Kind = transport::Event::Kind;
      if (event->kind == Kind::Frame) {
        if (event->frame.type == protocol::MessageType::Abort)
          fail("the run was aborted: " + protocol::decodeAbort(event->frame).reason);
        if (event->frame.type == protocol::MessageType::Refuse)
          fail("the coupler refused participant '" + name_ + "': " +
               protocol::decodeRefuse(event->frame).reason);
        return std::move(event->frame);
      }
      fail(std::string("lost the coupler (") + event->message + ")");
    }
  }
  [[noreturn]] void fail(const std::string& message) {
    state_ = State::Failed;
    throw PeerError(message);
  }

  void initialize() {
    require(State::Defining, "initialize()");
    for (const auto& [n, m] : meshes_)
      if (m.vertices() == 0)
        throw Error("initialize(): mesh '" + n + "' has no vertices; call setMeshVertices first");
    const adapter::CouplerAddress where = adapter::findCoupler(scene_);
    transport::keepFreedMemory();
    const transport::ChannelOptions options = config::channelOptions(scene_.coupler);
    transport::ConnectLock connectLock; // held until the coupler's Welcome (see ConnectLock)
    if (transport::MpiPortAddress::matches(where.address)) {
      const runtime::RunDirectory run = config::runDirectory(scene_.output);
      transport::useOmpiServer(run.ompiServerUriFile());
      transport::MpiEngine::instance(); // initialises MPI before connectGroup() asks it
      channel_ = transport::connectMpiPort(where.address, inbox_, options,
                                           scene_.coupler.connectTimeout, connectGroup(),
                                           run.mpiConnectLockFile(), &connectLock);
    } else {
      io_.emplace(inbox_);
      channel_ = transport::connectSocket(io_->context(), where.address, inbox_, options,
                                          scene_.coupler.connectTimeout);
    }
    channel_->send(protocol::encode(protocol::Hello{name_, rank_, size_, where.token, scene_.name}));
    const protocol::Welcome welcome = protocol::decodeWelcome(awaitFrame());
    connectLock.release(); // the coupler's accept for this job has returned: the next may connect
    implicit_ = welcome.implicit;
    for (const auto& [n, m] : meshes_)
      channel_->send(protocol::encode(
          protocol::MeshMessage{n, m.coordinates, m.triangles, m.quads, m.edges}));
    protocol::Initialize init;
    for (const auto& e : scene_.coupling.exchanges)
      if (e.from == name_ && e.initialize) init.data.push_back(block(e.fromMesh, e.data));
    channel_->send(protocol::encode(init));
    state_ = State::Running;
    log::debug("initialized; waiting for the first window");
    receiveStep();
    channel_->markEstablished();
  }

  /// The ranks that connect together over an MPI port: the whole job of a parallel participant.
  MPI_Comm connectGroup() const {
    if (size_ == 1) return MPI_COMM_SELF;
    int worldSize = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &worldSize);
    if (worldSize != size_)
      throw Error("participant '" + name_ + "': " + std::to_string(size_) + " ranks declared, but " +
                  "MPI_COMM_WORLD has " + std::to_string(worldSize) + "; over mpi-port a parallel " +
                  "participant must be its own MPI job (mpirun -np " + std::to_string(size_) + ")");
    return MPI_COMM_WORLD;
  }

  protocol::DataBlock block(const std::string& meshName, const std::string& data) {
    const Buffer& b = writes_.at({meshName, data});
    return protocol::DataBlock{meshName, data, b.dimension, b.values};
  }

  void receiveStep() {
    protocol::Step step = protocol::decodeStep(awaitFrame());
    for (auto& b : step.data) {
      auto it = reads_.find({b.mesh, b.data});
      if (it == reads_.end() || b.dimension != it->second.dimension ||
          b.values.size() != it->second.values.size())
        fail("the coupler sent unexpected data '" + b.data + "' on mesh '" + b.mesh + "' (" +
             std::to_string(b.values.size()) + " values of dimension " + std::to_string(b.dimension) + ")");
      it->second.values = std::move(b.values);
    }
    window_ = step.window;
    windowSize_ = step.windowSize;
    timeInWindow_ = 0.0;
    readCheckpoint_ = step.action == protocol::StepAction::RepeatWindow;
    writeCheckpoint_ = step.writeCheckpoint;
    windowComplete_ = step.action != protocol::StepAction::RepeatWindow;
    if (step.action == protocol::StepAction::Finish) state_ = State::Finished;
    // The solver's part starts now: decoding and copying the data above was transfer.
    stepReceived_ = std::chrono::steady_clock::now();
  }

  void advance(double dt) {
    require(State::Running, "advance()");
    const double left = windowSize_ - timeInWindow_;
    if (!(dt > 0.0) || dt > left * (1 + 1e-12) + 1e-14)
      throw Error("advance(" + std::to_string(dt) + "): dt must be > 0 and <= getMaxTimeStepSize() = " +
                  std::to_string(left));
    timeInWindow_ += dt;
    readCheckpoint_ = writeCheckpoint_ = false;
    if (windowSize_ - timeInWindow_ > 1e-12 * windowSize_) {
      windowComplete_ = false; // subcycling: nothing to exchange yet
      return;
    }
    // The write buffers lend their values to the message for encoding (no copy) and get them back.
    protocol::Advance msg;
    msg.window = window_;
    msg.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - stepReceived_).count();
    for (auto& [key, b] : writes_)
      msg.data.push_back(protocol::DataBlock{key.first, key.second, b.dimension, std::move(b.values)});
    protocol::Frame frame = protocol::encode(msg);
    std::size_t k = 0;
    for (auto& [key, b] : writes_) b.values = std::move(msg.data[k++].values);
    channel_->send(std::move(frame));
    receiveStep();
  }

  void finalize() {
    if (state_ == State::Defining) { // never coupled: nothing to say goodbye to
      state_ = State::Finalized;
      return;
    }
    require(State::Finished, "finalize()");
    channel_->send(protocol::encodeEmpty(protocol::MessageType::Finalize));
    const protocol::Frame bye = awaitFrame();
    if (bye.type != protocol::MessageType::Goodbye)
      fail("the coupler answered finalize() with " + protocol::toString(bye.type));
    state_ = State::Finalized;
    channel_->close();
  }

  std::string name_;
  config::Scene scene_;
  int rank_ = 0, size_ = 1;
  std::map<std::string, LocalMesh> meshes_;
  std::map<Key, Buffer> writes_, reads_;
  bool initialWrites_ = false;
  State state_ = State::Defining;
  transport::Inbox inbox_;
  std::optional<transport::IoThread> io_;
  std::shared_ptr<transport::Channel> channel_;
  bool implicit_ = false;
  long window_ = 0;
  double windowSize_ = 0.0, timeInWindow_ = 0.0;
  bool readCheckpoint_ = false, writeCheckpoint_ = false, windowComplete_ = false;
  std::chrono::steady_clock::time_point stepReceived_{}; ///< when the last Step was taken in
};

// --- public API: checks here, work in Impl ------------------------------------------------------

Participant::Participant(std::string_view name, std::string_view scenePath, int rank, int size)
    : impl_(std::make_unique<Impl>(name, scenePath, rank, size)) {}

Participant::~Participant() = default;

int Participant::getMeshDimensions(std::string_view mesh) const {
  impl_->mesh(mesh, "getMeshDimensions()");
  return 3;
}

int Participant::getDataDimensions(std::string_view mesh, std::string_view data) const {
  impl_->mesh(mesh, "getDataDimensions()");
  auto& i = *impl_;
  if (auto it = i.writes_.find({std::string(mesh), std::string(data)}); it != i.writes_.end())
    return it->second.dimension;
  return i.buffer(i.reads_, mesh, data, "getDataDimensions()", "write or read").dimension;
}

bool Participant::writesData(std::string_view mesh, std::string_view data) const {
  impl_->mesh(mesh, "writesData()");
  return impl_->writes_.count({std::string(mesh), std::string(data)}) > 0;
}

void Participant::setMeshVertices(std::string_view meshName, std::span<const double> coordinates,
                                  std::span<VertexID> ids) {
  impl_->require(State::Defining, "setMeshVertices()");
  LocalMesh& m = impl_->mesh(meshName, "setMeshVertices()");
  if (coordinates.size() != 3 * ids.size())
    throw Error("setMeshVertices(" + std::string(meshName) + "): got " +
                std::to_string(coordinates.size()) + " coordinates for " +
                std::to_string(ids.size()) + " ids, expected " + std::to_string(3 * ids.size()) +
                " (3 x " + std::to_string(ids.size()) + ", interleaved x y z)");
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (!std::isfinite(coordinates[i]))
      throw Error("setMeshVertices(" + std::string(meshName) + "): coordinate " +
                  std::to_string(i % 3) + " of vertex " + std::to_string(i / 3) + " is not finite");
  const auto first = static_cast<VertexID>(m.vertices());
  m.coordinates.insert(m.coordinates.end(), coordinates.begin(), coordinates.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = first + static_cast<VertexID>(i);
  // Data buffers follow the mesh size.
  for (auto* map : {&impl_->writes_, &impl_->reads_})
    for (auto& [key, b] : *map)
      if (key.first == meshName) b.values.resize(b.dimension * m.vertices(), 0.0);
}

VertexID Participant::setMeshVertex(std::string_view mesh, std::span<const double> coordinates) {
  VertexID id = 0;
  setMeshVertices(mesh, coordinates, std::span<VertexID>(&id, 1));
  return id;
}

int Participant::getMeshVertexSize(std::string_view mesh) const {
  return static_cast<int>(impl_->mesh(mesh, "getMeshVertexSize()").vertices());
}

void Participant::setMeshTriangles(std::string_view meshName, std::span<const VertexID> ids) {
  impl_->require(State::Defining, "setMeshTriangles()");
  LocalMesh& m = impl_->mesh(meshName, "setMeshTriangles()");
  if (ids.size() % 3 != 0)
    throw Error("setMeshTriangles(" + std::string(meshName) + "): " + std::to_string(ids.size()) +
                " ids is not a multiple of 3");
  impl_->checkIds(m, ids, meshName, "setMeshTriangles()");
  m.triangles.insert(m.triangles.end(), ids.begin(), ids.end());
}

void Participant::setMeshQuads(std::string_view meshName, std::span<const VertexID> ids) {
  impl_->require(State::Defining, "setMeshQuads()");
  LocalMesh& m = impl_->mesh(meshName, "setMeshQuads()");
  if (ids.size() % 4 != 0)
    throw Error("setMeshQuads(" + std::string(meshName) + "): " + std::to_string(ids.size()) +
                " ids is not a multiple of 4");
  impl_->checkIds(m, ids, meshName, "setMeshQuads()");
  m.quads.insert(m.quads.end(), ids.begin(), ids.end());
}

void Participant::setMeshEdges(std::string_view meshName, std::span<const VertexID> ids) {
  impl_->addEdges(meshName, ids, "setMeshEdges()");
}

void Participant::setMeshEdge(std::string_view meshName, VertexID first, VertexID second) {
  const VertexID ids[] = {first, second};
  impl_->addEdges(meshName, ids, "setMeshEdge()");
}

bool Participant::requiresInitialData() const {
  return impl_->state_ == State::Defining && impl_->initialWrites_;
}

void Participant::initialize() { impl_->initialize(); }
void Participant::advance(double dt) { impl_->advance(dt); }
void Participant::finalize() { impl_->finalize(); }

bool Participant::isCouplingOngoing() const { return impl_->state_ == State::Running; }
bool Participant::isTimeWindowComplete() const { return impl_->windowComplete_; }

double Participant::getMaxTimeStepSize() const {
  impl_->require(State::Running, "getMaxTimeStepSize()");
  return impl_->windowSize_ - impl_->timeInWindow_;
}

bool Participant::requiresWritingCheckpoint() const {
  return impl_->implicit_ && impl_->writeCheckpoint_;
}

bool Participant::requiresReadingCheckpoint() const {
  return impl_->implicit_ && impl_->readCheckpoint_;
}

void Participant::writeData(std::string_view meshName, std::string_view data,
                            std::span<const VertexID> ids, std::span<const double> values) {
  auto& i = *impl_;
  if (i.state_ != State::Defining && i.state_ != State::Running)
    i.require(State::Running, "writeData()");
  const LocalMesh& m = i.mesh(meshName, "writeData()");
  Buffer& b = i.buffer(i.writes_, meshName, data, "writeData()", "write");
  if (values.size() != b.dimension * ids.size())
    throw Error("writeData(" + std::string(meshName) + ", " + std::string(data) + "): got " +
                std::to_string(values.size()) + " values for " + std::to_string(ids.size()) +
                " vertex ids, expected " + std::to_string(b.dimension * ids.size()) + " (" +
                std::to_string(b.dimension) + " x " + std::to_string(ids.size()) + ")");
  i.checkIds(m, ids, meshName, "writeData()");
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw DataError("writeData(" + std::string(meshName) + ", " + std::string(data) +
                      "): non-finite value " + std::to_string(values[k]) + " at vertex " +
                      std::to_string(ids[k / b.dimension]) + "; the solver has diverged");
  for (std::size_t v = 0; v < ids.size(); ++v)
    for (int d = 0; d < b.dimension; ++d)
      b.values[b.dimension * ids[v] + d] = values[b.dimension * v + d];
}

void Participant::readData(std::string_view meshName, std::string_view data,
                           std::span<const VertexID> ids, double relativeReadTime,
                           std::span<double> values) const {
  auto& i = *impl_;
  i.require(State::Running, "readData()");
  const LocalMesh& m = i.mesh(meshName, "readData()");
  const Buffer& b = i.buffer(i.reads_, meshName, data, "readData()", "read");
  const double left = i.windowSize_ - i.timeInWindow_;
  if (relativeReadTime < 0.0 || relativeReadTime > left * (1 + 1e-12) + 1e-14)
    throw Error("readData(" + std::string(data) + "): relativeReadTime " +
                std::to_string(relativeReadTime) + " is outside [0, " + std::to_string(left) + "]");
  if (values.size() != b.dimension * ids.size())
    throw Error("readData(" + std::string(meshName) + ", " + std::string(data) + "): buffer of " +
                std::to_string(values.size()) + " values for " + std::to_string(ids.size()) +
                " vertex ids, expected " + std::to_string(b.dimension * ids.size()));
  i.checkIds(m, ids, meshName, "readData()");
  for (std::size_t v = 0; v < ids.size(); ++v)
    for (int d = 0; d < b.dimension; ++d)
      values[b.dimension * v + d] = b.values[b.dimension * ids[v] + d];
}

} // namespace systole
