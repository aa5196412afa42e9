#pragma once
// The `settings:` of a navier-stokes or stokes participant, read and checked from a scene:
//
//   settings:
//     mesh: ../meshes/fluid/tube.geo   # .msh (format 4) or .geo (meshed on load); relative to the
//                                       # scene; or {file: ...} (common/runtime/SceneVocabulary.hpp)
//     density: 1000                     # ρ [kg/m³]
//     viscosity: 0.004                  # μ [Pa s]
//     time-step: 1.0e-3                 # [s]; steps are cut to the coupling window
//     time-scheme: bdf2                 # bdf1 | bdf2
//     element: taylor-hood              # taylor-hood (P2–P1, accurate) | p1p1 (stabilized
//                                       # equal order, fast: NavierStokesSolver.hpp says why)
//     linearization: newton             # newton | picard | semi-implicit (one linear solve per
//                                       # step); default newton, semi-implicit for p1p1, which
//                                       # rejects newton
//     linear-solver: lagged-lu          # or {type: lagged-lu, petsc-options: "", tolerance: 1e-10}
//                                       # direct (MUMPS) | lagged-lu (GMRES on an earlier MUMPS
//                                       # LU, PetscLinearSolver.hpp) | fieldsplit (Schur + hypre)
//                                       # | ilu (GMRES + ILU(0), p1p1 only); default: on triangles
//                                       # lagged-lu (taylor-hood) or direct (p1p1); on tetrahedra
//                                       # fieldsplit (taylor-hood, measured 2.6x faster on the
//                                       # 4 708-tet bench pipe) or ilu (p1p1, bench/fluid)
//     petsc-options: ""                 # extra PETSc options, e.g. "-ksp_monitor" (the block's win)
//     linear-tolerance: 1e-10           # relative (the block's tolerance wins)
//     boundaries:                       # one entry per boundary physical group
//       inlet:  {type: velocity-inlet, profile: parabolic, peak: 0.3,
//                time: {type: ramp, duration: 0.1}}         # or sine/table/constant
//       outlet: {type: windkessel, resistance: 1e7, distal-resistance: 1e8, compliance: 1e-9}
//       wall:   {type: wall}
//     initial: {velocity: [0, 0, 0], pressure: 0}            # uniform flow at t = 0 [m/s, Pa]
//     mesh-motion: {method: harmonic, stiffening: 1.0}       # or biharmonic; laplacian-smoothing, tolerance
//                                                            # incremental: true (on the previous
//                                                            # step's mesh); large motion: biharmonic
//                                                            # with stiffening 0 (MeshMotion.hpp)
//     interface: {group: wall, write: pressure}              # or interface: wall (pressure)
//                                                            # coupled runs: pressure | traction
//                                                            # | force (below)
//     wall-motion: {group: wall, direction: radial, amplitude: 1e-4, period: 1.0}  # standalone
//     output: {dir: out/fluid, every: 10, watch: [{name: mid, point: [0, 0, 0.05]}],
//              forces: {obstacle: [cylinder, flag], flag: [flag]}}
//                                    # dir moves under $SYSTOLE_OUTPUT_DIR when that is set; watch
//                                    # as the scene's output.watch (the map {mid: [x, y, z]} too)
//
// A standalone run (systole-fluid --standalone) ends at the scene's time.end.
//
// interface.write, the data the fluid writes on the interface vertices (the fluid's action on
// the wall), each in its own configuration:
//   pressure  Pressure [Pa], the vertex value of the P1 pressure (1 per vertex);
//   traction  Traction [Pa], force per CURRENT (deformed) area: the nodal force over the
//             vertex's share of the interface length/area at the end of the step (3 per vertex);
//   force     Force [N; N/m in 2D, per unit depth], nodal forces of the discrete momentum
//             residual, configuration-independent (3 per vertex); with Taylor–Hood each edge
//             node's force is split equally between the edge's two vertices, so the interface
//             vertices' forces sum to the group's force exactly.
// output.forces: per name, the total force on the union of the listed wall groups, from the same
// residual, to <dir>/forces-<name>.csv (time,fx,fy,fz [N; N/m in 2D]): one row per step in a
// standalone run, per completed window in a coupled one (as the watch points), none at t = 0.
//
// Boundary types: wall, velocity-inlet, pressure-inlet, traction-free, pressure-outlet,
// resistance, windkessel, symmetry. Unknown keys are rejected with the nearest known one.
#include "common/runtime/SceneVocabulary.hpp"
#include "common/yaml/Settings.hpp"
#include "fluid-solver/ns/MeshMotion.hpp"
#include "fluid-solver/ns/NavierStokesSettings.hpp"

#include <optional>
#include <string>

namespace systole::fluid::ns {

struct WallMotion {
  std::string group;
  bool radial = true;                                  ///< about the z axis (3D) / in y (2D)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY(); ///< when not radial
  double amplitude = 0.0;                              ///< [m]
  double period = 1.0;                                 ///< [s]
  /// Displacement of a vertex at reference position x and time t.
  Eigen::Vector3d at(const Eigen::Vector3d& x, int dim, double t) const;
};

enum class InterfaceData { Pressure, Traction, Force };
/// The coupling data name the fluid writes: "Pressure", "Traction" or "Force".
inline const char* dataName(InterfaceData data) {
  return data == InterfaceData::Traction ? "Traction"
         : data == InterfaceData::Force  ? "Force"
                                         : "Pressure";
}

/// One `output.forces` entry: the total force on the union of `groups`.
struct ForceOutput {
  std::string name;                ///< file forces-<name>.csv
  std::vector<std::string> groups; ///< wall groups of the mesh
  std::string key;                 ///< "<file>:<line>: <dotted key>", for errors found later
};

struct FluidSceneSettings {
  std::string meshPath; ///< resolved against the scene's directory
  NavierStokesSettings flow;
  MeshMotionSettings motion;
  double timeStep = 1e-3;
  std::string interfaceGroup;
  InterfaceData interfaceData = InterfaceData::Pressure;
  std::optional<WallMotion> wallMotion;
  std::string outputDir;
  int outputEvery = 0; ///< 0: no field output
  std::vector<runtime::WatchPoint> watchPoints;
  std::vector<ForceOutput> forces; ///< groups checked against the mesh by FluidRunner
  bool linearSolverGiven = false; ///< false: FluidRunner picks by the mesh's dimension
  double endTime = 0; ///< standalone runs: the scene's time.end [s]

  /// Reads participants.<name>.settings; `model` is navier-stokes or stokes; `ownMesh` the
  /// participant's mesh, the one a watch point may name ("": any). Records every problem in the
  /// scene's error list and throws them together (ConfigError).
  static FluidSceneSettings read(const yaml::Settings& settings, const std::string& model,
                                 const std::string& sceneFile, const std::string& ownMesh = "");
};

} // namespace systole::fluid::ns
