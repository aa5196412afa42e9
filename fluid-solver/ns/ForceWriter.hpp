#pragma once
// The `output.forces` files: per entry, the total force of the fluid on the union of its wall
// groups (NavierStokesSolver::force, the discrete momentum residual) as `<dir>/forces-<name>.csv`,
// columns time,fx,fy,fz [N; N/m in 2D, per unit depth; fz = 0 there]. Values are written with 17
// significant digits, so a row read back is the double force() returned.
#include "fluid-solver/ns/FluidSceneSettings.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace systole::fluid::ns {

class ForceWriter {
public:
  /// Throws ConfigError "<file>:<line>: <key>: ..." for a group the mesh does not have (listing
  /// the mesh's groups) or one whose velocity is not prescribed (its residual is no force).
  static void check(const std::vector<ForceOutput>& forces, const NavierStokesSolver& solver);

  /// Creates (truncates) the files and writes their header; Error when one cannot be created.
  ForceWriter(const std::string& dir, std::vector<ForceOutput> forces);
  /// One row per file at the solver's current time.
  void write(const NavierStokesSolver& solver);

private:
  std::vector<ForceOutput> forces_;
  std::vector<std::unique_ptr<std::ofstream>> files_;
};

} // namespace systole::fluid::ns
