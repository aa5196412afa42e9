#pragma once
// The `settings:` of a participant with model solid-fe, read and checked in one place:
//
//   settings:
//     mesh: {file: ../meshes/solid/x.geo, order: 2, size: 0.004}   # .msh read as is; .geo meshed
//     material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}
//     boundary: [{group: clamp, type: fixed}, {group: sym, type: symmetry}]
//     loads:
//       gravity: [0, -2]
//       surface: [{group: inner, type: pressure, value: 1e5, follower: true},
//                 {group: tip, type: traction, value: [0, -10]}]
//     time: {scheme: generalized-alpha, spectral-radius: 0.8}   # static | newmark | generalized-alpha
//     static: {load-steps: 1}
//     newton: {max-iterations: 30, residual-tolerance: 1e-8, increment-tolerance: 1e-8,
//              load-stiffness: auto,   # follower-load tangent: auto | full | symmetric | off
//              tangent-reuse: 0.1}     # dynamic steps keep the factored tangent while each
//                                      # iteration cuts the residual 10x (0: new every iteration)
//     linear-solver: {type: cholmod, petsc-options: "-ksp_type cg -pc_type hypre"}  # | umfpack | petsc
//                               # or linear-solver: cholmod
//     interface: {group: interface, read: Pressure}  # coupling: the boundary group whose nodes
//                               # are exchanged and what is read there: Pressure | Traction |
//                               # Force (or interface: GROUP and read-data: DATA)
//     output: {dir: out/x, every: 10, watch: [{name: A, point: [0.6, 0.2, 0]}]}
//                               # the keys every solver shares: common/runtime/SceneVocabulary.hpp
//
// Loads: a `pressure` in loads.surface follows the deformed surface unless `follower: false`
// (always the reference surface with linear-elastic); a `traction` there is dead, per REFERENCE
// area. What the solid reads from the coupler (read-data) acts on the deformed surface (reference
// one with linear-elastic): Pressure [Pa] as -p n da; Traction [Pa] as a Cauchy traction, force
// per DEFORMED area, ∫ N t da (what a fluid writes); Force [N; N/m in 2D] as nodal forces added
// to f_ext as they are (what a conservative mapping or convert: pressure-to-force delivers).
//
// The mesh path is relative to the scene file's directory (as the fluid's; `mesh: FILE` is
// {file: FILE}); output.dir to the directory the solver runs in (the repository root for
// scripts/run), moved under $SYSTOLE_OUTPUT_DIR when that is set.
#include "common/fem/LinearSolver.hpp"
#include "common/fem/WatchPoints.hpp"
#include "common/yaml/Settings.hpp"
#include "solid-solver/fe/Material.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <string>
#include <vector>

namespace systole::solid {

struct BoundaryCondition {
  std::string group;
  std::string type; ///< fixed | symmetry
};

struct SurfaceLoadSettings {
  std::string group;
  SurfaceLoadKind kind = SurfaceLoadKind::Pressure; ///< Pressure or Traction (per reference area)
  bool follower = true;                             ///< pressure only
  std::vector<double> value;
};

struct SolidFeSettings {
  std::string meshFile;
  int meshOrder = 1;
  double meshSize = 0;
  Material material;
  std::vector<BoundaryCondition> boundary;
  std::vector<double> gravity;
  std::vector<SurfaceLoadSettings> surfaceLoads;
  IntegratorSettings integrator;
  int loadSteps = 1;
  std::string interfaceGroup;
  SurfaceLoadKind readData = SurfaceLoadKind::Pressure; ///< coupled: what is read at the interface
  std::string outputDir;
  int fieldsEvery = 1;
  std::vector<fem::WatchPoint> watch;
  // Standalone runs: the scene's time.window and time.end.
  double timeStep = 0, endTime = 0;

  /// Reads participants.<participant>.settings and the scene's time section; throws ConfigError
  /// with every problem found ("<file>:<line>: <key>: ..."). `coupled`: the interface group is
  /// required (the coupled run's check, made by --check as well).
  static SolidFeSettings fromScene(const yaml::Settings& scene, const std::string& participant,
                                   bool coupled = false);
};

/// "Pressure", "Traction", "Force" (the coupler's data names) and back.
SurfaceLoadKind readDataFromName(const std::string& name);
std::string dataNameOf(SurfaceLoadKind kind);

} // namespace systole::solid
