#pragma once
// The fluid's view of a fem::Mesh (read from a gmsh file or taken from the gmsh model in memory;
// tests build meshes with the gmsh API): the straight-sided triangles (2D) or tetrahedra (3D) on
// their corner vertices, positively oriented, and the boundary facets of every named physical
// group. Second-order gmsh elements are accepted; only their corner nodes are used, since the
// Taylor–Hood velocity nodes are generated from the edges (fluid-solver/ns/VelocitySpace.hpp).
// Vertices are numbered in the order the cells first use them.
#include "common/fem/Mesh.hpp"

#include <Eigen/Dense>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace systole::fluid::ns {

struct FluidMesh {
  int dim = 0;                                ///< 2 or 3
  Eigen::Matrix3Xd points;                    ///< vertex coordinates [m]; z = 0 in 2D
  std::vector<std::array<int, 4>> cells;      ///< vertex indices, dim + 1 used, positive volume
  /// Boundary facets (dim vertices each, unused entries −1) of each (dim−1)-dimensional group.
  std::map<std::string, std::vector<std::array<int, 3>>> boundaries;
  std::string source;                         ///< file name or "gmsh model", for messages

  int vertexCount() const { return static_cast<int>(points.cols()); }
  int cellCount() const { return static_cast<int>(cells.size()); }
  /// The facets of `group`; throws ConfigError naming the group, the source and the known groups.
  const std::vector<std::array<int, 3>>& boundary(const std::string& group) const;
  /// Sorted vertex indices on `group`'s facets.
  std::vector<int> boundaryVertices(const std::string& group) const;
  /// Signed volume (area in 2D) of cell `c` with its vertices at `x` (3 × vertexCount()).
  double signedVolume(const Eigen::Matrix3Xd& x, int c) const;
  /// The cells back as a fem::Mesh of Tri3/Tet4 on these vertices (node tag v + 1, cell tag
  /// c + 1, no groups): what the partitioner and the output writers take.
  fem::Mesh linearMesh() const;
};

/// The fluid's view of `mesh`. Throws ConfigError for a mesh without triangles or tetrahedra, or
/// with cells of another type; DataError for a degenerate cell (naming it). Cells of negative
/// orientation are reordered, not rejected: gmsh meshes of either orientation are valid input.
FluidMesh fluidMeshOf(const fem::Mesh& mesh);

/// Reads a gmsh mesh file (.msh, or a .geo meshed with its own settings) in a freshly restarted
/// gmsh session, so that no option set by an earlier mesh of the process applies. Throws like
/// fem::readGmshMesh and fluidMeshOf.
FluidMesh readGmshFile(const std::string& path);

/// The same from the gmsh model currently loaded.
FluidMesh fromGmshModel(const std::string& sourceName = "gmsh model");

} // namespace systole::fluid::ns
