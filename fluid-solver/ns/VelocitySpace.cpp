#include "fluid-solver/ns/VelocitySpace.hpp"
#include "fluid-solver/ns/TaylorHoodKernel.hpp"

#include <set>
#include <unordered_map>

namespace systole::fluid::ns {

const std::vector<std::pair<int, int>>& cellEdges(int dim) {
  static const std::vector<std::pair<int, int>> triangle{{0, 1}, {1, 2}, {2, 0}};
  static const std::vector<std::pair<int, int>> tetrahedron{{0, 1}, {1, 2}, {2, 0},
                                                             {0, 3}, {1, 3}, {2, 3}};
  return dim == 2 ? triangle : tetrahedron;
}

const std::vector<std::pair<int, int>>& facetEdges(int dim) {
  static const std::vector<std::pair<int, int>> segment{{0, 1}};
  static const std::vector<std::pair<int, int>> triangle{{0, 1}, {1, 2}, {2, 0}};
  return dim == 2 ? segment : triangle;
}

VelocitySpace::VelocitySpace(const FluidMesh& mesh, int degree)
    : dim_(mesh.dim), degree_(degree), vertexCount_(mesh.vertexCount()), mesh_(&mesh) {
  std::unordered_map<long long, int> edgeIndex;
  const long long n = vertexCount_;
  auto edgeNode = [&](int a, int b, bool create) {
    const long long key = std::min(a, b) * n + std::max(a, b);
    const auto found = edgeIndex.find(key);
    if (found != edgeIndex.end()) return found->second + vertexCount_;
    if (!create) return -1;
    const int index = static_cast<int>(edges_.size());
    edgeIndex.emplace(key, index);
    edges_.emplace_back(std::min(a, b), std::max(a, b));
    return index + vertexCount_;
  };
  cellNodes_.reserve(mesh.cells.size());
  for (const auto& cell : mesh.cells) {
    std::array<int, 10> nodes{};
    nodes.fill(-1);
    for (int k = 0; k <= dim_; ++k) nodes[k] = cell[k];
    int slot = dim_ + 1;
    if (degree_ == 2)
      for (const auto& [a, b] : cellEdges(dim_)) nodes[slot++] = edgeNode(cell[a], cell[b], true);
    cellNodes_.push_back(nodes);
  }
  for (const auto& [name, facets] : mesh.boundaries) {
    auto& list = facetNodes_[name];
    for (const auto& facet : facets) {
      std::array<int, 6> nodes{};
      nodes.fill(-1);
      for (int k = 0; k < dim_; ++k) nodes[k] = facet[k];
      int slot = dim_;
      if (degree_ == 2)
        for (const auto& [a, b] : facetEdges(dim_))
          nodes[slot++] = edgeNode(facet[a], facet[b], false);
      list.push_back(nodes);
    }
    std::set<int> unique;
    for (const auto& facet : list)
      for (int k = 0; k < facetNodeCount(); ++k) unique.insert(facet[k]);
    groupNodes_[name].assign(unique.begin(), unique.end());
  }
}

const std::vector<std::array<int, 6>>& VelocitySpace::facetNodes(const std::string& group) const {
  const auto found = facetNodes_.find(group);
  if (found == facetNodes_.end()) mesh_->boundary(group); // throws the descriptive error
  return found->second;
}

const std::vector<int>& VelocitySpace::groupNodes(const std::string& group) const {
  const auto found = groupNodes_.find(group);
  if (found == groupNodes_.end()) mesh_->boundary(group); // throws the descriptive error
  return found->second;
}

Eigen::Matrix3Xd VelocitySpace::nodePositions(const Eigen::Matrix3Xd& vertices) const {
  return extendToNodes(vertices);
}

Eigen::MatrixXd VelocitySpace::extendToNodes(const Eigen::MatrixXd& vertexValues) const {
  Eigen::MatrixXd nodes(vertexValues.rows(), nodeCount());
  nodes.leftCols(vertexCount_) = vertexValues;
  for (std::size_t e = 0; e < edges_.size(); ++e)
    nodes.col(vertexCount_ + static_cast<int>(e)) =
        0.5 * (vertexValues.col(edges_[e].first) + vertexValues.col(edges_[e].second));
  return nodes;
}

void VelocitySpace::shapeValues(const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const {
  if (degree_ == 1) values = lambda.head(dim_ + 1);
  else p2Shape(dim_, lambda, values, nullptr);
}

// Exact integrals over a straight facet per unit measure. P1: 1/d for each vertex. P2: vertex
// functions 1/6 and the midpoint 2/3 on a segment; 0 and 1/3 on a triangle.
double VelocitySpace::facetShapeIntegral(int local) const {
  if (degree_ == 1) return 1.0 / dim_;
  if (dim_ == 2) return local < 2 ? 1.0 / 6.0 : 2.0 / 3.0;
  return local < 3 ? 0.0 : 1.0 / 3.0;
}

} // namespace systole::fluid::ns
