#include "ParticipantHub.hpp"

#include "Coupler.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"

#include <algorithm>

namespace systole::daemon {

using protocol::MessageType;
using transport::Event;
using Clock = transport::Inbox::Clock;

namespace {
Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

/// Values of `block` for vertices [first, first + count) of its mesh.
protocol::DataBlock slice(const protocol::DataBlock& block, std::size_t first, std::size_t count) {
  protocol::DataBlock part{block.mesh, block.data, block.dimension, {}};
  const auto d = static_cast<std::size_t>(block.dimension);
  part.values.assign(block.values.begin() + static_cast<std::ptrdiff_t>(first * d),
                     block.values.begin() + static_cast<std::ptrdiff_t>((first + count) * d));
  return part;
}
} // namespace

std::string ParticipantHub::Link::who(std::size_t rank) const {
  if (ranks.size() == 1) return "participant '" + name + "'";
  return "participant '" + name + "' (rank " + std::to_string(rank) + "/" +
         std::to_string(ranks.size()) + ")";
}

ParticipantHub::ParticipantHub(const config::Scene& scene, std::string token,
                               transport::Inbox& inbox, transport::Listener* listener)
    : scene_(scene), token_(std::move(token)), inbox_(inbox), listener_(listener) {
  for (const auto& name : scene.participantOrder) {
    const auto& settings = scene.participants.at(name);
    Link& l = links_[name];
    l.name = name;
    l.ranks.resize(static_cast<std::size_t>(settings.ranks));
    for (auto& r : l.ranks)
      for (const auto& m : settings.meshes) r.parts[m];
  }
}

ParticipantHub::Link& ParticipantHub::link(const std::string& participant) {
  auto it = links_.find(participant);
  if (it == links_.end()) throw Error("internal: unknown participant " + participant);
  return it->second;
}

bool ParticipantHub::allInitialized() const {
  return std::all_of(links_.begin(), links_.end(),
                     [](const auto& kv) { return kv.second.initialized; });
}

void ParticipantHub::gather(double timeout) {
  const auto deadline = after(timeout);
  while (!allInitialized()) {
    if (pump(deadline)) continue;
    std::string missing, uninitialized;
    auto add = [](std::string& list, const std::string& item) {
      list += (list.empty() ? "" : ", ") + item;
    };
    for (const auto& [name, l] : links_)
      for (std::size_t r = 0; r < l.ranks.size(); ++r) {
        const std::string who = l.ranks.size() == 1 ? name : name + " rank " + std::to_string(r);
        if (!l.ranks[r].channel) add(missing, who);
        else if (!l.ranks[r].initialized) add(uninitialized, who);
      }
    std::string message = "waited " + std::to_string(static_cast<int>(timeout)) +
                          " s (coupler.connect-timeout) for participants:";
    if (!missing.empty()) message += " never connected: " + missing + ";";
    if (!uninitialized.empty()) message += " connected but never called initialize(): " + uninitialized + ";";
    message += " start them with the scene's solver command, or use `systole run`";
    throw PeerError(message);
  }
  running_ = true;
  for (auto& [name, l] : links_)
    for (auto& r : l.ranks) r.channel->markEstablished(); // no more accepts: peer-timeout holds
  log::info("all ", links_.size(), " participants initialized");
}

void ParticipantHub::rejected() {
  if (listener_ && !running_) listener_->expectAnother();
}

bool ParticipantHub::pump(Clock::time_point deadline) {
  auto event = inbox_.pop(deadline);
  if (!event) return false;
  switch (event->kind) {
  case Event::Kind::Connected:
    if (running_) {
      refuse(event->channel, "the run has already started");
    } else {
      pending_[event->id] = event->channel;
      log::debug("connection from ", event->channel->peer());
    }
    return true;
  case Event::Kind::Frame: {
    if (auto p = pending_.find(event->id); p != pending_.end()) {
      auto channel = p->second;
      pending_.erase(p);
      handshake(channel, event->frame);
      return true;
    }
    auto who = participantOf_.find(event->id);
    if (who == participantOf_.end()) return true; // a refused connection still talking
    Link& l = link(who->second.participant);
    const std::size_t rank = who->second.rank;
    if (event->frame.type == MessageType::Abort)
      lost(l, rank, "aborted: " + protocol::decodeAbort(event->frame).reason);
    if (running_) l.ranks[rank].frames.push_back(std::move(event->frame));
    else setupMessage(l, rank, event->frame);
    return true;
  }
  case Event::Kind::Closed:
  case Event::Kind::Failed: {
    if (event->id == 0) throw PeerError("cannot accept connections: " + event->message);
    if (auto p = pending_.find(event->id); p != pending_.end()) {
      log::warning("connection from ", p->second->peer(), " dropped before its handshake: ",
                   event->message);
      pending_.erase(p);
      rejected();
      return true;
    }
    auto who = participantOf_.find(event->id);
    if (who == participantOf_.end()) return true;
    Link& l = link(who->second.participant);
    Rank& r = l.ranks[who->second.rank];
    r.closed = true;
    const bool saidFinalize = std::any_of(r.frames.begin(), r.frames.end(), [](const auto& f) {
      return f.type == MessageType::Finalize;
    });
    if (r.finalized || saidFinalize) return true;
    lost(l, who->second.rank,
         event->kind == Event::Kind::Closed
             ? "disconnected (the process died or closed its connection)"
             : "lost: " + event->message);
  }
  }
  return true;
}

void ParticipantHub::lost(const Link& l, std::size_t rank, const std::string& what) const {
  std::string when = running_ ? " in window " + std::to_string(l.window + 1) : " during start-up";
  throw PeerError(l.who(rank) + " " + what + when);
}

void ParticipantHub::refuse(const std::shared_ptr<transport::Channel>& channel,
                            const std::string& reason) {
  log::warning("refused connection from ", channel->peer(), ": ", reason);
  channel->send(protocol::encode(protocol::Refuse{reason}));
  channel->close();
  rejected();
}

void ParticipantHub::handshake(const std::shared_ptr<transport::Channel>& channel,
                               const protocol::Frame& frame) {
  protocol::Hello hello;
  try {
    hello = protocol::decodeHello(frame);
  } catch (const protocol::ProtocolError& e) {
    log::warning("closing connection from ", channel->peer(), ": ", e.what());
    channel->close();
    rejected();
    return;
  }
  if (hello.token != token_)
    return refuse(channel, "wrong run token for participant '" + hello.participant + "' (a process of " +
                               "this run presents the token `systole run` gives it, or the one in " +
                               addressFilePath(scene_) + ")");
  if (hello.scene != scene_.name)
    return refuse(channel, "participant '" + hello.participant + "' was started with scene '" +
                               hello.scene + "', this coupler runs '" + scene_.name + "'");
  auto it = links_.find(hello.participant);
  if (it == links_.end()) {
    std::string names;
    for (const auto& n : scene_.participantOrder) names += (names.empty() ? "" : ", ") + n;
    return refuse(channel, "unknown participant '" + hello.participant + "' (the scene has: " + names + ")");
  }
  Link& l = it->second;
  const auto ranks = static_cast<std::int32_t>(l.ranks.size());
  if (hello.size != ranks || hello.rank < 0 || hello.rank >= hello.size)
    return refuse(channel, "participant '" + hello.participant + "' connected as rank " +
                               std::to_string(hello.rank) + " of " + std::to_string(hello.size) +
                               ", but the scene gives it " + std::to_string(ranks) +
                               " rank(s) (participants." + l.name + ".ranks)");
  Rank& r = l.ranks[static_cast<std::size_t>(hello.rank)];
  if (r.channel) return refuse(channel, l.who(static_cast<std::size_t>(hello.rank)) + " is already connected");
  r.channel = channel;
  channel->setPeer(l.who(static_cast<std::size_t>(hello.rank)));
  participantOf_[channel->id()] = RankOf{l.name, static_cast<std::size_t>(hello.rank)};
  channel->send(protocol::encode(protocol::Welcome{config::isImplicit(scene_.coupling.scheme)}));
  log::info(l.who(static_cast<std::size_t>(hello.rank)), " connected");
}

void ParticipantHub::setupMessage(Link& l, std::size_t rank, const protocol::Frame& frame) {
  Rank& r = l.ranks[rank];
  try {
    if (frame.type == MessageType::Mesh) {
      protocol::MeshMessage m = protocol::decodeMesh(frame);
      auto slot = r.parts.find(m.mesh);
      if (slot == r.parts.end())
        throw PeerError("sent mesh '" + m.mesh + "', which the scene does not give it");
      if (slot->second) throw PeerError("sent mesh '" + m.mesh + "' twice");
      slot->second = std::move(m);
    } else if (frame.type == MessageType::Initialize) {
      for (const auto& [name, part] : r.parts)
        if (!part) throw PeerError("called initialize() without defining mesh '" + name + "'");
      r.initialData = protocol::decodeInitialize(frame).data;
      r.initialized = true;
      if (std::all_of(l.ranks.begin(), l.ranks.end(), [](const Rank& x) { return x.initialized; }))
        assemble(l);
    } else {
      throw PeerError("sent " + protocol::toString(frame.type) +
                      " before initialize() completed");
    }
  } catch (const Error& e) {
    lost(l, rank, std::string("broke the protocol: ") + e.what());
  }
}

void ParticipantHub::assemble(Link& l) {
  for (const auto& [name, unused] : l.ranks.front().parts) {
    mesh::Mesh mesh;
    mesh.name = name;
    mesh.owner = l.name;
    for (auto& r : l.ranks) {
      const protocol::MeshMessage& part = *r.parts.at(name);
      const std::size_t first = mesh.coordinates.size() / 3;
      r.offset[name] = first;
      if (part.coordinates.size() % 3 != 0)
        throw PeerError("mesh '" + name + "' has " + std::to_string(part.coordinates.size()) +
                        " coordinates, not a multiple of 3");
      const std::size_t count = part.coordinates.size() / 3;
      mesh.coordinates.insert(mesh.coordinates.end(), part.coordinates.begin(), part.coordinates.end());
      // A rank numbers its vertices from 0; in the whole mesh they follow the earlier ranks'.
      for (auto [from, to] : {std::pair{&part.triangles, &mesh.triangles},
                              std::pair{&part.quads, &mesh.quads},
                              std::pair{&part.edges, &mesh.edges}})
        for (std::int32_t id : *from) {
          if (id < 0 || static_cast<std::size_t>(id) >= count)
            throw PeerError("mesh '" + name + "': a cell names vertex " + std::to_string(id) +
                            " of a part with " + std::to_string(count) + " vertices");
          to->push_back(static_cast<std::int32_t>(first) + id);
        }
    }
    mesh.validate();
    log::info("mesh '", mesh.name, "' of '", l.name, "': ", mesh.vertexCount(), " vertices",
              l.ranks.size() > 1 ? " from " + std::to_string(l.ranks.size()) + " ranks" : "", ", ",
              mesh.triangles.size() / 3, " triangles, ", mesh.quads.size() / 4, " quads, ",
              mesh.edges.size() / 2, " edges");
    meshes_[name] = std::move(mesh);
  }
  // Initial data: the same blocks from every rank, joined in rank order.
  l.initialData = l.ranks.front().initialData;
  for (std::size_t k = 1; k < l.ranks.size(); ++k) {
    const auto& blocks = l.ranks[k].initialData;
    if (blocks.size() != l.initialData.size())
      throw PeerError("rank " + std::to_string(k) + " sent other initial data than rank 0");
    for (std::size_t b = 0; b < blocks.size(); ++b)
      l.initialData[b].values.insert(l.initialData[b].values.end(), blocks[b].values.begin(),
                                     blocks[b].values.end());
  }
  l.initialized = true;
}

const mesh::Mesh& ParticipantHub::mesh(const std::string& name) const { return meshes_.at(name); }

const std::vector<protocol::DataBlock>& ParticipantHub::initialData(const std::string& p) const {
  return links_.at(p).initialData;
}

void ParticipantHub::sendStep(const std::string& participant, const protocol::Step& step) {
  Link& l = link(participant);
  l.window = step.window;
  if (l.ranks.size() == 1) return l.ranks.front().channel->send(protocol::encode(step));
  for (Rank& r : l.ranks) {
    protocol::Step part = protocol::withoutData(step);
    for (const auto& b : step.data)
      part.data.push_back(slice(b, r.offset.at(b.mesh), r.parts.at(b.mesh)->coordinates.size() / 3));
    r.channel->send(protocol::encode(part));
  }
}

protocol::Advance ParticipantHub::awaitAdvance(const std::string& participant) {
  Link& l = link(participant);
  protocol::Advance whole;
  for (std::size_t k = 0; k < l.ranks.size(); ++k) {
    Rank& r = l.ranks[k];
    while (r.frames.empty()) pump(Clock::now() + std::chrono::seconds(1));
    protocol::Frame frame = std::move(r.frames.front());
    r.frames.pop_front();
    protocol::Advance part;
    try {
      part = protocol::decodeAdvance(frame);
    } catch (const protocol::ProtocolError& e) {
      lost(l, k, std::string("broke the protocol: ") + e.what());
    }
    if (k == 0) {
      whole = std::move(part);
      continue;
    }
    if (part.window != whole.window || part.data.size() != whole.data.size())
      lost(l, k, "sent window " + std::to_string(part.window + 1) + " with " +
                     std::to_string(part.data.size()) + " data while rank 0 sent window " +
                     std::to_string(whole.window + 1) + " with " + std::to_string(whole.data.size()));
    // The ranks solve at once: the participant took as long as its slowest rank.
    whole.solveSeconds = std::max(whole.solveSeconds, part.solveSeconds);
    for (std::size_t b = 0; b < part.data.size(); ++b) {
      if (part.data[b].mesh != whole.data[b].mesh || part.data[b].data != whole.data[b].data)
        lost(l, k, "sent data '" + part.data[b].data + "' where rank 0 sent '" + whole.data[b].data + "'");
      auto& values = whole.data[b].values;
      values.insert(values.end(), part.data[b].values.begin(), part.data[b].values.end());
    }
  }
  return whole;
}

void ParticipantHub::finish(double timeout) {
  const auto deadline = after(timeout);
  for (auto& [name, l] : links_) {
    for (std::size_t k = 0; k < l.ranks.size(); ++k) {
      Rank& r = l.ranks[k];
      while (!r.finalized) {
        if (r.frames.empty()) {
          if (!pump(deadline))
            throw PeerError(l.who(k) + " did not call finalize() within " +
                            std::to_string(static_cast<int>(timeout)) + " s after the last window");
          continue;
        }
        protocol::Frame frame = std::move(r.frames.front());
        r.frames.pop_front();
        if (frame.type != MessageType::Finalize)
          lost(l, k, "sent " + protocol::toString(frame.type) + " after the coupling finished");
        r.finalized = true;
        r.channel->send(protocol::encodeEmpty(MessageType::Goodbye));
        r.channel->close();
      }
    }
  }
}

void ParticipantHub::abortAll(const std::string& reason) {
  for (auto& [name, l] : links_)
    for (auto& r : l.ranks) {
      if (!r.channel || r.closed || r.finalized) continue;
      r.channel->send(protocol::encode(protocol::Abort{reason}));
      r.channel->close();
    }
  for (auto& [id, channel] : pending_) channel->close();
}

} // namespace systole::daemon
