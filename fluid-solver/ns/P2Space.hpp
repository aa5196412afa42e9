#pragma once
// The Taylor–Hood node layout on a FluidMesh: P1 (pressure) nodes are the mesh vertices; P2
// (velocity) nodes are the vertices followed by one node per edge, at the edge midpoint (straight
// elements). Local node order per cell: vertices 0..d, then edges in `cellEdges(dim)` order; per
// boundary facet: its vertices, then its edges in `facetEdges(dim)` order.
#include "fluid-solver/ns/FluidMesh.hpp"

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace systole::fluid::ns {

/// Local vertex pairs of a cell's edges (3 in 2D, 6 in 3D).
const std::vector<std::pair<int, int>>& cellEdges(int dim);
/// Local vertex pairs of a boundary facet's edges (1 in 2D, 3 in 3D).
const std::vector<std::pair<int, int>>& facetEdges(int dim);

class P2Space {
public:
  explicit P2Space(const FluidMesh& mesh);

  int dim() const { return dim_; }
  int vertexCount() const { return vertexCount_; }
  int nodeCount() const { return static_cast<int>(edges_.size()) + vertexCount_; }
  /// Nodes per cell: 6 (2D) or 10 (3D); per facet: 3 or 6.
  int cellNodeCount() const { return dim_ == 2 ? 6 : 10; }
  int facetNodeCount() const { return dim_ == 2 ? 3 : 6; }
  const std::vector<std::array<int, 10>>& cellNodes() const { return cellNodes_; }
  /// P2 nodes of every boundary facet of `group` (throws like FluidMesh::boundary).
  const std::vector<std::array<int, 6>>& facetNodes(const std::string& group) const;
  /// Sorted P2 nodes on `group`.
  std::vector<int> groupNodes(const std::string& group) const;
  /// Vertex pair of edge node `node` (node ≥ vertexCount()).
  std::pair<int, int> edgeVertices(int node) const { return edges_[node - vertexCount_]; }
  /// All P2 node coordinates for the given vertex coordinates (midpoints of straight edges).
  Eigen::Matrix3Xd nodePositions(const Eigen::Matrix3Xd& vertices) const;
  /// Extends a per-vertex field (rows = components) to all P2 nodes by linear interpolation.
  Eigen::MatrixXd extendToNodes(const Eigen::MatrixXd& vertexValues) const;

private:
  int dim_;
  int vertexCount_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<std::array<int, 10>> cellNodes_;
  std::map<std::string, std::vector<std::array<int, 6>>> facetNodes_;
  const FluidMesh* mesh_; // borrowed for error messages of facetNodes(); outlives the space
};

} // namespace systole::fluid::ns
