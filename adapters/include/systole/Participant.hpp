#pragma once
// systole::Participant — what a solver links to join a coupled run.
//
// Life cycle (calls in any other order throw systole::Error naming the call and the state):
//
//   systole::Participant p("Fluid", "scene.yaml");          // reads the scene, does not connect yet
//   p.setMeshVertices("Fluid-Nodes", coords, ids);            // once per mesh, before initialize()
//   if (p.requiresInitialData()) p.writeData(...);            // data marked `initialize: true`
//   p.initialize();                                           // connects, sends meshes, waits
//   while (p.isCouplingOngoing()) {
//     if (p.requiresWritingCheckpoint()) saveState();
//     double dt = std::min(solverDt, p.getMaxTimeStepSize());
//     p.readData("Fluid-Nodes", "CrossSectionLength", ids, dt, area);
//     solveStep(dt);
//     p.writeData("Fluid-Nodes", "Pressure", ids, pressure);
//     p.advance(dt);
//     if (p.requiresReadingCheckpoint()) restoreState(); else acceptStep();
//   }
//   p.finalize();
//
// Finding the coupler: $SYSTOLE_COUPLER (e.g. tcp://127.0.0.1:40123) and $SYSTOLE_TOKEN when set
// (the launcher sets both; on another host $SYSTOLE_TOKEN_FILE, a 0600 file, instead), else the address file the coupler writes into the scene's output dir
// (<output.dir>/.systole/coupler), waited for up to coupler.connect-timeout.
//
// Buffer layouts: coordinates are interleaved x0 y0 z0 x1 y1 z1 ... (meshes are 3D; 1D and 2D
// solvers pass 0 for unused coordinates). Vector data are interleaved the same way; scalar data
// one value per vertex. Vertex ids are the indices returned by setMeshVertices, 0-based and
// contiguous per mesh in the order vertices were set.
//
// Errors: every failure (wrong call order, unknown mesh/data, wrong buffer size, NaN written, a
// peer that died, the coupler gone) throws systole::Error with a one-line message. After an error
// thrown by advance()/initialize() the run is over: exit non-zero.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

namespace systole {

using VertexID = std::int32_t;

class Participant {
public:
  /// `name` must be a participant of the scene; `rank`/`size` describe this process among the
  /// participant's ranks: `size` must equal the scene's participants.<name>.ranks (default 1) and
  /// 0 <= rank < size. Each rank registers its own part of every mesh (see setMeshVertices).
  /// Throws ConfigError for an invalid scene, an unknown participant name or a rank/size the
  /// scene does not give it.
  Participant(std::string_view name, std::string_view scenePath, int rank = 0, int size = 1);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // --- meshes (before initialize) -----------------------------------------------------------
  /// Always 3.
  int getMeshDimensions(std::string_view mesh) const;
  /// 1 for scalar data, 3 for vector data.
  int getDataDimensions(std::string_view mesh, std::string_view data) const;
  /// True when the scene has this participant write `data` on `mesh`: for optional outputs
  /// (e.g. DisplacementDelta) that a solver produces only when some exchange carries them.
  bool writesData(std::string_view mesh, std::string_view data) const;
  /// Adds vertices; `coordinates.size()` must be 3 × `ids.size()`. Fills `ids`.
  void setMeshVertices(std::string_view mesh, std::span<const double> coordinates,
                       std::span<VertexID> ids);
  /// Adds one vertex and returns its id.
  VertexID setMeshVertex(std::string_view mesh, std::span<const double> coordinates);
  int getMeshVertexSize(std::string_view mesh) const;
  /// Triangles as vertex-id triples (size a multiple of 3); quads as quadruples.
  void setMeshTriangles(std::string_view mesh, std::span<const VertexID> ids);
  void setMeshQuads(std::string_view mesh, std::span<const VertexID> ids);
  /// Edges, the connectivity of a 2D interface (a polyline in the z = 0 plane), as vertex-id
  /// pairs: a0 b0 a1 b1 ... (size a multiple of 2). They make nearest-projection,
  /// scaled-consistent and convert: pressure-to-force usable in 2D. For pressure-to-force, orient
  /// each edge a -> b with the fluid on its left (z up): its normal (b - a) x e_z then points
  /// from the fluid into the wall (see coupler/mapping/PressureToForce.hpp).
  /// Preconditions (each checked, systole::Error naming the call and the mesh): before
  /// initialize(); ids returned by setMeshVertices for this mesh. The coupler rejects an edge with
  /// two equal ids or zero length when the run starts.
  void setMeshEdges(std::string_view mesh, std::span<const VertexID> ids);
  /// Adds one edge first -> second (same checks as setMeshEdges).
  void setMeshEdge(std::string_view mesh, VertexID first, VertexID second);

  // --- steering -----------------------------------------------------------------------------
  /// True before initialize() when this participant writes data marked `initialize: true`.
  bool requiresInitialData() const;
  /// Connects, sends the meshes (and initial data), waits until the coupler starts the run.
  void initialize();
  /// Sends this participant's part of the window when dt completes it, waits for the answer.
  /// dt must be > 0 and <= getMaxTimeStepSize() (+1e-12 relative).
  void advance(double dt);
  /// Tells the coupler this participant is done; returns when it has acknowledged.
  void finalize();

  /// True from initialize() until the coupler ends the run (then call finalize()).
  bool isCouplingOngoing() const;
  /// True when no window is in progress: after initialize(), and after an advance() that ended a
  /// window the coupler accepted (explicit schemes: every window; implicit: once converged or
  /// at max-iterations). False while subcycling and after an advance() whose window is repeated.
  bool isTimeWindowComplete() const;
  /// Time left in the current window [s].
  double getMaxTimeStepSize() const;
  /// A query (asking again gives the same answer, nothing is consumed), as preCICE v3's: true in
  /// implicit schemes from the start of a window (after initialize() or the advance() that
  /// completed the previous window) until the first advance() in it; save your state then. A
  /// repeated window starts from that checkpoint, so it is not asked for again. Always false in
  /// explicit schemes.
  bool requiresWritingCheckpoint() const;
  /// A query like requiresWritingCheckpoint(): true after an advance() whose window did not
  /// converge, until the next advance(): restore the saved state and repeat the window.
  bool requiresReadingCheckpoint() const;

  // --- data -----------------------------------------------------------------------------------
  /// Values for the given vertices; `values.size()` == dimension × `ids.size()`. Non-finite values
  /// are rejected with an error naming the data and the first bad vertex.
  void writeData(std::string_view mesh, std::string_view data, std::span<const VertexID> ids,
                 std::span<const double> values);
  /// The data the coupler sent for the current window. The coupler exchanges one value per vertex
  /// and window (for the window's end), so data are piecewise constant in time, as preCICE's
  /// waveform of degree 0: every `relativeReadTime` in [0, getMaxTimeStepSize()] (measured from
  /// the solver's current time, as in preCICE) reads that value; subcycling solvers pass their
  /// step's dt and get it too. A time outside that range throws systole::Error.
  void readData(std::string_view mesh, std::string_view data, std::span<const VertexID> ids,
                double relativeReadTime, std::span<double> values) const;

private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace systole
