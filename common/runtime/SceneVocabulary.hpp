#pragma once
// The keys every solver's `settings:` share, read in one place so they mean the same in each:
//
//   mesh: ../meshes/x.geo                 # or {file: ../meshes/x.geo, ...}: relative to the
//                                         # scene file's directory, always; the file must exist
//   linear-solver: TYPE                   # or {type: TYPE, petsc-options: "...", tolerance: 1e-10}
//   interface: GROUP                      # or {group: GROUP, write: DATA} / {group, read: DATA}
//   output:
//     dir: out/x                          # moved under $SYSTOLE_OUTPUT_DIR when that is set
//     every: 10                           # fields every 10th step (0: none; default 1)
//     watch: [{name: A, point: [0.6, 0.2, 0]}, ...]   # the scene's own form (output.watch);
//                                         # `mesh`, if given, must be this participant's mesh;
//                                         # 2 coordinates mean z = 0
//
// Each reader records its problems in the document's error list ("file:line: key: message")
// and returns what it could read; the caller throws them with the rest.
#include "common/yaml/Settings.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace systole::runtime {

/// The mesh file the required key `mesh` of `settings` names (a path, or a mapping whose `file`
/// is the path; the caller reads and finish()es the mapping's other keys), resolved against the
/// directory of `sceneFile`; "" and an error when missing.
struct MeshFile {
  std::string path;
  yaml::Settings block; ///< settings.mesh
  yaml::Settings key;   ///< where the path is written, for messages
  /// Records an error on the key unless the file exists (gmsh would only log a missing one).
  void requireExisting() const;
};
MeshFile readMeshFile(const yaml::Settings& settings, const std::string& sceneFile);

struct LinearSolverBlock {
  bool given = false; ///< false: the key is absent, the solver picks
  std::string type;
  std::optional<std::string> petscOptions; ///< when the block gives them
  double tolerance = 0; ///< only where the solver reads one
};
/// `linear-solver: TYPE` or `{type, petsc-options[, tolerance]}`; `type` one of `types`.
/// `tolerance` given: the block also takes `tolerance` (relative), default that value.
LinearSolverBlock readLinearSolver(const yaml::Settings& node, const std::vector<std::string>& types,
                                   const std::string& fallback,
                                   std::optional<double> tolerance = std::nullopt);

struct InterfaceBlock {
  std::string group; ///< "" when absent
  std::string data;  ///< one of the choices, the fallback when not given
  bool dataGiven = false;
};
/// `interface: GROUP` or `{group: GROUP, <dataKey>: DATA}`, DATA one of `data`.
InterfaceBlock readInterface(const yaml::Settings& node, const std::string& dataKey,
                             const std::vector<std::string>& data, const std::string& fallback);

struct WatchPoint {
  std::string name;            ///< the file watch-<name>.csv
  std::array<double, 3> point; ///< [m]; the nearest node is watched
};
/// output.watch as the scene writes it: a list of {name, point[, mesh]}; names unique and made
/// of letters, digits, '_' and '-'. `ownMesh`: the participant's mesh, the only `mesh` allowed
/// ("": any).
/// The map {name: [x, y, z]} is read as well (the fluid's older form).
std::vector<WatchPoint> readWatchPoints(const yaml::Settings& watch, const std::string& ownMesh);

struct OutputBlock {
  std::string dir;
  int every = 1; ///< field output every `every` steps, 0: none
  std::vector<WatchPoint> watch;
};
/// output: {dir, every, watch}; `defaultDir` when dir is not given. The caller reads its own
/// further keys (the fluid's forces) and finish()es the block.
OutputBlock readOutput(const yaml::Settings& output, const std::string& defaultDir,
                       const std::string& ownMesh);

} // namespace systole::runtime
