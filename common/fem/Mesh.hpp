#pragma once
// An unstructured finite-element mesh: node coordinates, the cells of the mesh's dimension, and
// named physical groups (volumes and boundary facets) as read from gmsh. Node indices are 0-based
// and contiguous; gmsh's node and element tags are kept only to name things in error messages.
#include "common/fem/CellType.hpp"

#include <Eigen/Dense>

#include <cstddef>
#include <string>
#include <vector>

namespace systole::fem {

/// Cells of one type, nodes stored cell by cell (nodeCountOf(type) per cell, gmsh order).
struct CellBlock {
  CellType type = CellType::Tri3;
  std::vector<int> nodes;
  std::vector<std::size_t> tags; ///< gmsh element tag of each cell
  int size() const { return static_cast<int>(tags.size()); }
  int nodesPerCell() const { return nodeCountOf(type); }
  const int* cell(int c) const { return nodes.data() + static_cast<std::size_t>(c) * nodesPerCell(); }
};

/// A gmsh physical group: its name, dimension and elements (one block per element type).
struct PhysicalGroup {
  std::string name;
  int dimension = 0;
  int tag = 0;
  std::vector<CellBlock> blocks;
  int cellCount() const;
  /// Every node touched by the group, sorted, without repeats.
  std::vector<int> nodes() const;
};

class Mesh {
public:
  /// Where the mesh came from ("file.msh" or "gmsh model 'name'"), for error messages.
  std::string source;
  /// 2 for plane meshes (z ignored), 3 for volumes: the largest element dimension present.
  int dimension = 0;
  /// Node coordinates, 3 per node (z = 0 for plane meshes).
  std::vector<double> coordinates;
  std::vector<std::size_t> nodeTags;
  /// All elements of the mesh's dimension, one block per type.
  std::vector<CellBlock> cells;
  std::vector<PhysicalGroup> groups;

  int nodeCount() const { return static_cast<int>(nodeTags.size()); }
  int cellCount() const;
  Eigen::Vector3d point(int node) const {
    return {coordinates[3 * node], coordinates[3 * node + 1], coordinates[3 * node + 2]};
  }
  /// The group named `name`, or nullptr.
  const PhysicalGroup* findGroup(const std::string& name) const;
  /// The group named `name`; throws ConfigError naming the mesh, the group and the groups that
  /// exist when there is none. `dimension` (when ≥ 0) must match: "boundary" or "volume".
  const PhysicalGroup& group(const std::string& name, int dimension = -1) const;

  /// Checks that every cell has a positive Jacobian determinant at its nodes and quadrature
  /// points (no inverted or degenerate cells; plane cells counter-clockwise) and that every node
  /// is used by some cell. Throws DataError "<source>: element <tag> (<type>) ...".
  void validate() const;
};

} // namespace systole::fem
