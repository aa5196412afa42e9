#pragma once
// The fluid's computational mesh: straight-sided triangles (2D) or tetrahedra (3D) and the
// boundary facets of every named physical group. Read from a gmsh .msh file (format 4; gmsh's own
// reader parses it) or taken from the gmsh model currently in memory (tests build meshes with the
// gmsh API). Second-order gmsh elements are accepted; only their corner nodes are used, since the
// Taylor–Hood velocity nodes are generated from the edges (fluid-solver/ns/VelocitySpace.hpp).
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
};

/// Reads a gmsh mesh file; initializes and finalizes gmsh itself (the caller must not hold a gmsh
/// session open). Throws ConfigError for an unreadable file, a mesh without triangles or
/// tetrahedra, or cells of mixed or unsupported type; DataError for an inverted or degenerate cell
/// (naming it). Cells of negative orientation are reordered, not rejected: gmsh meshes of either
/// orientation are valid input.
FluidMesh readGmshFile(const std::string& path);

/// The same from the gmsh model currently loaded (gmsh initialized by the caller).
FluidMesh fromGmshModel(const std::string& sourceName = "gmsh model");

} // namespace systole::fluid::ns
