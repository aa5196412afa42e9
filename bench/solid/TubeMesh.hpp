#pragma once
// The benchmark's mesh: a quarter of a thick tube wall (inner radius a, outer b, length L) of
// structured Hex8 cells, made with the gmsh API and written twice from the same nodes and cells:
// as a .msh for solid-fe and as a CalculiX .inp with the same boundary conditions and load.
#include <string>

namespace systole::bench {

struct TubeCase {
  double innerRadius = 1.0, outerRadius = 1.5, length = 2.0;
  int radialCells = 12, hoopCells = 40, axialCells = 64;
  double youngModulus = 2.1e5, poisson = 0.3, pressure = 700; // ≈ 1 % hoop strain: nonlinear matters
  int loadSteps = 4;
  /// The watch node: inner wall, on the x axis, mid-length.
  double watchX() const { return innerRadius; }
  double watchZ() const { return 0.5 * length; }
  /// Plane-strain Lamé radial displacement at r = a (linear theory).
  double lameInnerDisplacement() const;
};

struct TubeFiles {
  int nodes = 0, cells = 0, watchNode = 0;
};

/// Meshes the case with gmsh and writes `msh` (physical groups wall, inner, outer, symx, symy,
/// end0, end1) and `inp` (CalculiX: C3D8, *STATIC NLGEOM with fixed increments, follower pressure
/// *DLOAD on the inner faces, symmetry planes and both ends uz = 0, *NODE PRINT of the watch node).
TubeFiles writeTubeMeshes(const TubeCase& c, const std::string& msh, const std::string& inp);

} // namespace systole::bench
