#pragma once
// The coupler's side of every participant connection: handshake (token, name, scene), meshes and
// initial data, then Step/Advance traffic for the scheme. Single-threaded: everything happens in
// the caller's thread, popping transport events from one Inbox, so a participant that dies while
// the coupler waits for another is noticed at once.
//
// Parallel participants: each of a participant's N ranks (participants.<name>.ranks) connects on
// its own and sends its part of every mesh. The hub concatenates the parts in rank order into the
// one mesh the mappings see, and cuts every Step's data into the same parts; an Advance counts
// when all ranks sent theirs. (Chosen over "rank 0 gathers": no MPI needed inside the solver for
// TCP, and no extra copy through rank 0; see bench/transport.)
#include "coupler/config/Scene.hpp"
#include "coupler/mesh/Mesh.hpp"
#include "coupler/scheme/SchemeIo.hpp"
#include "common/transport/Inbox.hpp"
#include "common/transport/Listener.hpp"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace systole::daemon {

class ParticipantHub : public scheme::SchemeIo {
public:
  /// `listener` (may be null) is told about every refused connection, so a listener that counts
  /// its connections waits for the right one.
  ParticipantHub(const config::Scene& scene, std::string token, transport::Inbox& inbox,
                 transport::Listener* listener = nullptr);

  /// Accepts connections until every participant has shaken hands, sent its meshes and its
  /// Initialize. Refused connections (wrong token, unknown name, ...) are logged and dropped.
  /// Throws PeerError naming who never came (or never initialized) after `timeout` seconds.
  void gather(double timeout);

  const mesh::Mesh& mesh(const std::string& name) const;
  /// Initial data blocks a participant sent with Initialize.
  const std::vector<protocol::DataBlock>& initialData(const std::string& participant) const;

  void sendStep(const std::string& participant, const protocol::Step& step) override;
  protocol::Advance awaitAdvance(const std::string& participant) override;

  /// Waits for every participant's Finalize (up to `timeout` s), answers Goodbye, closes.
  void finish(double timeout);
  /// Tells every connected participant the run is over and why, then closes all connections.
  void abortAll(const std::string& reason);

private:
  /// One rank's connection and its part of each mesh.
  struct Rank {
    std::shared_ptr<transport::Channel> channel;
    std::deque<protocol::Frame> frames; ///< received, not yet consumed by the scheme
    std::map<std::string, std::optional<protocol::MeshMessage>> parts; ///< mesh -> this rank's part
    std::map<std::string, std::size_t> offset; ///< mesh -> first vertex of this rank's part
    std::vector<protocol::DataBlock> initialData;
    bool initialized = false;
    bool finalized = false;
    bool closed = false;
  };
  struct Link {
    std::string name;
    std::vector<Rank> ranks; ///< participants.<name>.ranks slots, filled as ranks connect
    bool initialized = false; ///< all ranks initialized, meshes assembled
    long window = 0; ///< window of the last Step sent, for messages
    std::vector<protocol::DataBlock> initialData; ///< assembled over the ranks
    std::string who(std::size_t rank) const; ///< "participant 'X'" or "participant 'X' (rank r/N)"
  };
  struct RankOf {
    std::string participant;
    std::size_t rank = 0;
  };

  /// Pops and dispatches one event; false if none arrived before `deadline`.
  bool pump(transport::Inbox::Clock::time_point deadline);
  void handshake(const std::shared_ptr<transport::Channel>& channel, const protocol::Frame& frame);
  void refuse(const std::shared_ptr<transport::Channel>& channel, const std::string& reason);
  void setupMessage(Link& link, std::size_t rank, const protocol::Frame& frame);
  void assemble(Link& link);
  [[noreturn]] void lost(const Link& link, std::size_t rank, const std::string& what) const;
  void rejected();
  Link& link(const std::string& participant);
  bool allInitialized() const;

  const config::Scene& scene_;
  std::string token_;
  transport::Inbox& inbox_;
  transport::Listener* listener_;
  bool running_ = false; ///< past gather(): frames are queued for the scheme
  std::map<transport::ChannelId, std::shared_ptr<transport::Channel>> pending_;
  std::map<transport::ChannelId, RankOf> participantOf_;
  std::map<std::string, Link> links_;
  std::map<std::string, mesh::Mesh> meshes_;
};

} // namespace systole::daemon
