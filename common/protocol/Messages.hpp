#pragma once
// The messages of the coupling protocol and their payload layouts. Conversation of one participant
// rank with the coupler:
//
//   P: Hello  -> C: Welcome | Refuse
//   P: Mesh (one per mesh), Initialize (initial data)  -> C: Step (first window)
//   P: Advance (data written in the window)            -> C: Step (next: new window, repeat, finish)
//   ... until a Step says Finish; then P: Finalize     -> C: Goodbye
//   Abort from either side at any time ends the run; Heartbeat frames keep a silent link alive.
#include "Frame.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace systole::protocol {

struct Hello {
  std::string participant;
  std::int32_t rank = 0;
  std::int32_t size = 1;
  std::string token;
  std::string scene; ///< scene name, so a participant started with another scene is refused
};

struct Welcome {
  bool implicit = false; ///< the scheme repeats windows: checkpoints are asked for
};

struct Refuse {
  std::string reason;
};

struct MeshMessage {
  std::string mesh;
  std::vector<double> coordinates; ///< xyz interleaved
  std::vector<std::int32_t> triangles; ///< 3 vertex ids per triangle
  std::vector<std::int32_t> quads;     ///< 4 vertex ids per quad
  std::vector<std::int32_t> edges;     ///< 2 vertex ids per edge (2D interfaces), after quads
};

struct DataBlock {
  std::string mesh;
  std::string data;
  std::int32_t dimension = 1;
  std::vector<double> values; ///< dimension values per vertex, vertex order of the mesh
};

struct Initialize {
  std::vector<DataBlock> data; ///< data the participant writes with `initialize: true`
};

enum class StepAction : std::uint8_t {
  NewWindow = 0,    ///< start window `window`; previous window (if any) is accepted
  RepeatWindow = 1, ///< not converged: restore the checkpoint and redo window `window`
  Finish = 2,       ///< coupling is over: call finalize()
};

struct Step {
  StepAction action = StepAction::NewWindow;
  bool writeCheckpoint = false; ///< implicit schemes, at the start of every window
  std::int64_t window = 0;      ///< 0-based window index
  double windowSize = 0.0;      ///< [s]
  std::vector<DataBlock> data;  ///< data this participant reads, mapped to its mesh
};

/// `step` with no data: the header every rank of a parallel participant gets before its own
/// slice of the data, without copying the whole payload per rank. A field added to Step belongs
/// here too.
inline Step withoutData(const Step& step) {
  Step header;
  header.action = step.action;
  header.writeCheckpoint = step.writeCheckpoint;
  header.window = step.window;
  header.windowSize = step.windowSize;
  return header;
}

struct Advance {
  std::int64_t window = 0; ///< the window the participant completed (consistency check)
  std::vector<DataBlock> data;
  /// [s] the solver's time for this part: from receiving the last Step to sending this Advance
  /// (subcycles included), measured by the adapter; for the coupler's timing.csv.
  double solveSeconds = 0.0;
};

struct Abort {
  std::string reason;
};

Frame encode(const Hello&);
Frame encode(const Welcome&);
Frame encode(const Refuse&);
Frame encode(const MeshMessage&);
Frame encode(const Initialize&);
Frame encode(const Step&);
Frame encode(const Advance&);
Frame encode(const Abort&);
/// Payload-less messages: Finalize, Goodbye, Heartbeat.
Frame encodeEmpty(MessageType type);

// Decoders check the frame type and consume the payload exactly; ProtocolError otherwise.
Hello decodeHello(const Frame&);
Welcome decodeWelcome(const Frame&);
Refuse decodeRefuse(const Frame&);
MeshMessage decodeMesh(const Frame&);
Initialize decodeInitialize(const Frame&);
Step decodeStep(const Frame&);
Advance decodeAdvance(const Frame&);
Abort decodeAbort(const Frame&);

} // namespace systole::protocol
