#pragma once
// The validated scene: plain structs, no YAML. SceneLoader builds them (parse + validate, with
// file:line errors); factories elsewhere build components from them. Units are SI throughout.
#include "common/runtime/RunDirectory.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace systole::config {

enum class SchemeKind { SerialExplicit, SerialImplicit, ParallelExplicit, ParallelImplicit };
inline bool isImplicit(SchemeKind k) {
  return k == SchemeKind::SerialImplicit || k == SchemeKind::ParallelImplicit;
}
inline bool isSerial(SchemeKind k) {
  return k == SchemeKind::SerialExplicit || k == SchemeKind::SerialImplicit;
}
enum class AccelerationMethod { None, Constant, Aitken, IqnIls, IqnImvj };
enum class QrFilter { None, Qr1, Qr2 };
enum class PreconditionerKind { Constant, Value, Residual, ResidualSum };
enum class ImvjRestart { None, Zero, LastWindow };
enum class ConvergenceKind { Absolute, Relative, ResidualRelative };
enum class MappingMethod { NearestNeighbor, NearestProjection, RbfGlobal, RbfPum };
enum class MappingConstraint { Consistent, Conservative, ScaledConsistent };
enum class RbfBasis {
  ThinPlateSpline,     ///< r^2 log r; scale-free; needs polynomial: linear
  Gaussian,            ///< exp(-(e r)^2), e = shape-parameter [1/m]
  InverseMultiquadric, ///< 1 / sqrt(1 + (e r)^2), e = shape-parameter [1/m]
  WendlandC2,          ///< compact, zero beyond support-radius [m]
  WendlandC4,
  WendlandC6
};
enum class RbfPolynomial { None, Linear };
enum class DataConversion { None, PressureToForce };

struct TimeSettings {
  double window = 0.0; ///< coupling time-window size [s], > 0
  double end = 0.0;    ///< end time [s], >= window
  /// Number of windows: round(end / window); SceneLoader rejects an end that is not a whole
  /// number of windows (to 1e-9 relative).
  long windows = 0;
};

struct CouplerSettings {
  /// tcp://HOST:PORT (port 0: any free port); `unix`: a Unix-domain socket in the run directory
  /// (all processes on the coupler's host; cheaper per message than loopback TCP); or `mpi-port`:
  /// an MPI port opened by the coupler (MPI_Open_port), found through an ompi-server the coupler
  /// starts in the run directory.
  std::string listen = "tcp://127.0.0.1:0";
  double connectTimeout = 30.0;  ///< [s] wait for all participants at start
  double peerTimeout = 60.0;     ///< [s] silence (no frame, not even a heartbeat) that counts as lost
  double heartbeat = 1.0;        ///< [s] heartbeat period, < peerTimeout / 2
  long maxFrameMiB = 256;        ///< hard frame size limit
  /// Where the launcher starts the coupler (`host:`); empty: on the launcher's own host.
  std::string host;
  /// How the launcher starts a process on another host (`remote-command:`), split into words
  /// (no shell): `{host}` is replaced in any word; the word `{command}` becomes the words
  /// `env SYSTOLE_...=... SOLVER ARGS...`, and the word `{shell-command}` the same as one
  /// shell-quoted word (ssh joins its arguments for the remote shell). So the run's address and
  /// token file (the token itself stays off command lines) reach the process even through ssh,
  /// which does not forward the environment. A participant may override it.
  std::string remoteCommand = "ssh {host} {shell-command}";
};

struct ParticipantSettings {
  std::string name;                ///< the key under `participants:`
  std::string solver;              ///< executable name (looked up in build/bin, then PATH) or path
  std::string model;               ///< e.g. tube-1d; the solver validates its own settings
  std::vector<std::string> meshes; ///< meshes this participant provides (`mesh:` or `meshes:`)
  /// Command-line arguments; {scene} and {participant} are substituted.
  std::vector<std::string> args = {"--scene", "{scene}", "--participant", "{participant}"};
  /// MPI ranks: 1 starts the solver directly; N > 1 starts it under `mpirun -np N`, and each
  /// rank registers its part of the interface mesh (concatenated in rank order by the coupler).
  int ranks = 1;
  /// Where the launcher starts this participant (`host:`, through the remote command); empty: on
  /// the launcher's host. With ranks > 1, mpirun itself runs there.
  std::string host;
  std::string remoteCommand; ///< `remote-command:`; empty: coupler.remote-command
  int line = 0; ///< line of the participant's key, for messages
};

/// The keys of an exchange's `mapping: {method: ..., ...}` block besides the method. The defaults
/// below are the scene defaults, except `constraint`: it defaults to conservative for data that are
/// totals (Force, and any exchange with convert: pressure-to-force), else consistent. SceneLoader
/// rejects a key that does not apply to the method or basis.
struct MappingSettings {
  MappingConstraint constraint = MappingConstraint::Consistent;
  RbfBasis basis = RbfBasis::ThinPlateSpline;    ///< rbf-global, rbf-pum
  double shapeParameter = 0.0; ///< [1/m] gaussian, inverse-multiquadric: required there, > 0
  double supportRadius = 0.0;  ///< [m] wendland-c2/c4/c6: required there, > 0
  RbfPolynomial polynomial = RbfPolynomial::Linear; ///< rbf-global, rbf-pum
  long clusterSize = 50; ///< rbf-pum: source vertices per cluster (about), >= 5
  /// rbf-pum: relative overlap of neighbouring clusters, (0, 0.9]: every vertex lies within
  /// (1 - overlap) of a cluster's weight reach from its centre (see mapping/RbfPumMapping.hpp).
  double overlap = 0.15;
};

struct ExchangeSettings {
  std::string data;     ///< e.g. Pressure
  int dimension = 1;    ///< 1 (scalar) or 3 (vector); known data names imply it
  std::string from, to; ///< participant names
  std::string fromMesh, toMesh; ///< resolved: the participant's only mesh, or "P/Mesh" qualified
  MappingMethod mapping = MappingMethod::NearestNeighbor;
  MappingSettings mappingSettings; ///< the rest of a `mapping: {method: ...}` block
  /// `convert: pressure-to-force`: the writer writes a scalar pressure p [Pa]; the reader receives
  /// nodal forces F_i = p_i a_i [N] (a_i: vertex area vector of the writer's mesh, see
  /// mapping::PressureToForce), mapped conservatively. Default none.
  DataConversion convert = DataConversion::None;
  std::string readData; ///< what the reader receives: `data`, or Force when converted
  int readDimension = 1; ///< `dimension`, or 3 when converted
  /// The writer writes this data before initialize() (e.g. the solid's undeformed area).
  bool initialize = false;
  /// `check-overlap:` before the first window the reader's mesh must meet the writer's
  /// (mapping/InterfaceOverlap.hpp, which justifies the default tolerance); `{tolerance: F}` sets
  /// the factor (> 0; of the local mesh size, or of the box size for a point cloud), `false`
  /// skips the check.
  bool checkOverlap = true;
  double overlapTolerance = 0.5;
  int line = 0;
};

struct ConvergenceSettings {
  std::string data;
  ConvergenceKind kind = ConvergenceKind::Relative;
  double limit = 1e-5;
  int line = 0;
};

struct AccelerationSettings {
  AccelerationMethod method = AccelerationMethod::None;
  std::vector<std::string> data; ///< data names the method acts on (stacked in this order)
  double relaxation = 0.5;       ///< constant: factor r of seed eq. 1, (0, 1]
  /// aitken, iqn-*: relaxation of the first iteration when there is no history yet, (0, 1]
  double initialRelaxation = 0.1;
  /// iqn-*: relaxation of the part of the residual the secant columns do not span, (0, 1].
  /// 1 is the classic method (a full fixed-point step there). Smaller values make the first
  /// iterations of a window, while the history is thin, behave like relaxation: the method
  /// starts with an inverse Jacobian -ω I instead of -I (for IQN-IMVJ: J_0 = (1 - ω) I).
  double complementRelaxation = 1.0;
  long columns = 50;      ///< iqn-*: most residual differences kept (newest first), >= 1
  long reuseWindows = 8;  ///< iqn-ils: past windows whose columns are reused, >= 0
  QrFilter filter = QrFilter::Qr2;
  double filterLimit = 1e-3; ///< qr1: |R_ii| < limit ||R||_F; qr2: ||orthogonal part|| < limit ||v||
  PreconditionerKind preconditioner = PreconditionerKind::ResidualSum;
  /// constant preconditioner: one weight per entry of `data`, > 0
  std::vector<double> preconditionerFactors;
  ImvjRestart restart = ImvjRestart::LastWindow; ///< iqn-imvj: how the Jacobian is bounded
  long chunkWindows = 16; ///< iqn-imvj: windows between restarts, >= 1
};

/// When an implicit window counts as diverging (stop with a message instead of iterating on).
struct DivergenceSettings {
  /// The residual grew in each of this many consecutive iterations (0: never).
  long growingIterations = 8;
  /// The residual grew above this factor times the larger of the window's first two residuals
  /// (0: never).
  double growthFactor = 1e3;
};

struct CouplingSettings {
  SchemeKind scheme = SchemeKind::SerialImplicit;
  /// serial: [first, second]; parallel: every participant (default: document order)
  std::vector<std::string> order;
  std::vector<ExchangeSettings> exchanges;
  std::vector<ConvergenceSettings> convergence; ///< implicit only; required there
  long maxIterations = 100;
  long minIterations = 1;
  /// What to do when a window reaches max-iterations unconverged: warn and go on, or stop.
  bool abortOnMaxIterations = false;
  /// What readers get at the start of a window (`predictor:`): the last window's converged values
  /// (constant), or their linear extrapolation from the last two windows (linear: 2 x_n - x_{n-1};
  /// the first window, with one level only, starts constant). A good prediction lets a smooth
  /// window converge in fewer iterations; it does not change what counts as converged.
  enum class Predictor { Constant, Linear } predictor = Predictor::Constant;
  AccelerationSettings acceleration;
  DivergenceSettings divergence;
};

struct WatchPoint {
  std::string name;               ///< output file watch-<name>.csv (watchFile())
  std::string mesh;               ///< a mesh of some participant
  std::vector<double> point;      ///< 3 coordinates; the nearest vertex is watched
};

/// The file the coupler writes a watch point to, relative to the output directory.
inline std::string watchFile(const std::string& watchPoint) { return "watch-" + watchPoint + ".csv"; }

/// How a quantity of interest turns a time series into one number (launcher/quantities/ has the
/// definitions, in Reductions.hpp).
enum class Reduction { Final, Min, Max, Mean, Amplitude, Frequency, Period, TimeOfMax, TimeOfMin, Crossing };
enum class CrossingDirection { Up, Down, Any };

/// One `output.quantities:` entry: a named number the launcher computes after a run from a CSV
/// time series in the output directory, optionally compared with a reference. SceneLoader rejects
/// a key that does not apply to the reduction (periods: frequency and period only; threshold,
/// direction: crossing only; scale: not for frequency, period, time-of-max and time-of-min).
struct QuantitySettings {
  std::string name;   ///< [A-Za-z0-9_-]+, unique: a row of quantities.csv
  std::string file;   ///< relative to the output directory, e.g. watch-tip.csv
  std::string column; ///< a column of `file`; its time column is `time`
  Reduction reduce = Reduction::Final;
  std::optional<double> from; ///< [s] only rows with time >= from are analysed; none: all
  double scale = 1.0;         ///< values are multiplied by it first (e.g. 1000: m -> mm)
  long periods = 1;           ///< frequency, period: over the last `periods` periods, >= 1
  double threshold = 0.0;     ///< crossing (required there), in scaled units
  CrossingDirection direction = CrossingDirection::Any; ///< crossing
  std::optional<double> reference; ///< expected value, in the result's unit; non-zero
  std::optional<double> tolerance; ///< relative to |reference|, >= 0; needs a reference
  int line = 0;                    ///< of the entry, for messages
};

struct OutputSettings {
  std::string dir = "out";       ///< relative to the working directory
  long every = 1;                ///< write watch points every N windows
  std::vector<WatchPoint> watch;
  std::vector<QuantitySettings> quantities;
};

/// The directory a run actually uses and its .systole/ files (common/runtime/RunDirectory.hpp):
/// $SYSTOLE_OUTPUT_DIR when set, else output.dir.
inline runtime::RunDirectory runDirectory(const OutputSettings& output) {
  return runtime::RunDirectory(output.dir);
}
inline std::string outputDirectory(const OutputSettings& output) { return runDirectory(output).path(); }

struct Scene {
  std::string file;              ///< path it was loaded from
  std::string name;              ///< `scene:`
  std::string description;
  std::vector<std::string> effects;
  TimeSettings time;
  CouplerSettings coupler;
  std::map<std::string, ParticipantSettings> participants;
  std::vector<std::string> participantOrder; ///< names in document order
  CouplingSettings coupling;
  OutputSettings output;

  const ParticipantSettings* findParticipant(const std::string& name) const {
    auto it = participants.find(name);
    return it == participants.end() ? nullptr : &it->second;
  }
};

} // namespace systole::config
