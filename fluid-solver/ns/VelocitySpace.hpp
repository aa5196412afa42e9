#pragma once
// The velocity node layout on a FluidMesh, for either element of the solver:
//   degree 2 (Taylor–Hood P2): the mesh vertices followed by one node per edge, at the edge
//            midpoint (straight elements);
//   degree 1 (stabilized P1): the mesh vertices only.
// Pressure (P1) nodes are always the vertices, so in both layouts velocity node v < vertexCount()
// is vertex v. Local node order per cell: vertices 0..d, then (P2) edges in `cellEdges(dim)`
// order; per boundary facet: its vertices, then (P2) its edges in `facetEdges(dim)` order.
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

class VelocitySpace {
public:
  /// `degree`: 1 or 2.
  VelocitySpace(const FluidMesh& mesh, int degree);

  int dim() const { return dim_; }
  int degree() const { return degree_; }
  int vertexCount() const { return vertexCount_; }
  int nodeCount() const { return static_cast<int>(edges_.size()) + vertexCount_; }
  /// Nodes per cell: d + 1 (P1) or 6 / 10 (P2); per facet: d (P1) or 3 / 6 (P2).
  int cellNodeCount() const { return degree_ == 1 ? dim_ + 1 : dim_ == 2 ? 6 : 10; }
  int facetNodeCount() const { return degree_ == 1 ? dim_ : dim_ == 2 ? 3 : 6; }
  const std::vector<std::array<int, 10>>& cellNodes() const { return cellNodes_; }
  /// Nodes of every boundary facet of `group` (throws like FluidMesh::boundary).
  const std::vector<std::array<int, 6>>& facetNodes(const std::string& group) const;
  /// Sorted nodes on `group` (built once: boundary conditions ask every step).
  const std::vector<int>& groupNodes(const std::string& group) const;
  /// Vertex pair of edge node `node` (P2, node ≥ vertexCount()).
  std::pair<int, int> edgeVertices(int node) const { return edges_[node - vertexCount_]; }
  /// All node coordinates for the given vertex coordinates (midpoints of straight edges).
  Eigen::Matrix3Xd nodePositions(const Eigen::Matrix3Xd& vertices) const;
  /// Extends a per-vertex field (rows = components) to all nodes by linear interpolation.
  Eigen::MatrixXd extendToNodes(const Eigen::MatrixXd& vertexValues) const;
  /// Shape function values of a cell at barycentric `lambda` (d + 1 entries), local node order.
  void shapeValues(const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const;
  /// ∫ N_a over a straight facet per unit facet measure, for local facet node `local`.
  double facetShapeIntegral(int local) const;

private:
  int dim_;
  int degree_;
  int vertexCount_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<std::array<int, 10>> cellNodes_;
  std::map<std::string, std::vector<std::array<int, 6>>> facetNodes_;
  std::map<std::string, std::vector<int>> groupNodes_;
  const FluidMesh* mesh_; // borrowed for error messages of facetNodes(); outlives the space
};

} // namespace systole::fluid::ns
