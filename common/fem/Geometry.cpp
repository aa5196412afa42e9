#include "common/fem/Geometry.hpp"

#include "common/Error.hpp"

#include <algorithm>
#include <sstream>

namespace systole::fem {

void cellCoordinates(const Mesh& mesh, const CellBlock& block, int c, Eigen::MatrixXd& X) {
  const int n = block.nodesPerCell();
  const int dim = mesh.dimension;
  X.resize(n, dim);
  const int* nodes = block.cell(c);
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < dim; ++k) X(a, k) = mesh.coordinates[3 * nodes[a] + k];
}

double jacobianDeterminant(const ReferenceElement& reference, const Eigen::MatrixXd& X,
                           const Eigen::Vector3d& xi) {
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  reference.evaluate(xi.data(), N, dN);
  const Eigen::MatrixXd J = X.transpose() * dN; // J_ik = dX_i/dξ_k
  return J.determinant();
}

double physicalGradients(const ReferenceElement& reference, const Eigen::MatrixXd& X,
                         const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& G) {
  Eigen::MatrixXd dN;
  reference.evaluate(xi.data(), N, dN);
  const Eigen::MatrixXd J = X.transpose() * dN;
  const double det = J.determinant();
  // ∇_X N_a = J^{-T} ∇_ξ N_a, rows: G = dN J^{-1}.
  G = dN * J.inverse();
  return det;
}

void facetNormal(const ReferenceElement& reference, const Eigen::MatrixXd& x,
                 const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::VectorXd& areaVector) {
  Eigen::MatrixXd dN;
  reference.evaluate(xi.data(), N, dN);
  const Eigen::MatrixXd T = x.transpose() * dN; // dim × (dim-1) tangents
  const int dim = static_cast<int>(x.cols());
  areaVector.resize(dim);
  if (dim == 2) {
    areaVector << T(1, 0), -T(0, 0);
  } else if (dim == 3) {
    const Eigen::Vector3d t1 = T.col(0), t2 = T.col(1);
    areaVector = t1.cross(t2);
  } else {
    areaVector.setOnes();
  }
}

std::vector<int> outwardSigns(const Mesh& mesh, const CellBlock& facets) {
  // node -> (block, cell) of the mesh's cells, to find the cell that holds each facet.
  std::vector<std::vector<std::pair<int, int>>> cellsOfNode(mesh.nodeCount());
  for (int b = 0; b < static_cast<int>(mesh.cells.size()); ++b) {
    const auto& block = mesh.cells[b];
    for (int c = 0; c < block.size(); ++c)
      for (int a = 0; a < cornerCountOf(block.type); ++a)
        cellsOfNode[block.cell(c)[a]].push_back({b, c});
  }
  const auto& facetReference = ReferenceElement::of(facets.type);
  const int corners = cornerCountOf(facets.type);
  std::vector<int> signs(facets.size(), 1);
  Eigen::MatrixXd x, X;
  Eigen::VectorXd N, area;
  for (int f = 0; f < facets.size(); ++f) {
    const int* nodes = facets.cell(f);
    auto candidates = cellsOfNode[nodes[0]];
    std::sort(candidates.begin(), candidates.end());
    for (int a = 1; a < corners; ++a) {
      auto other = cellsOfNode[nodes[a]];
      std::sort(other.begin(), other.end());
      std::vector<std::pair<int, int>> common;
      std::set_intersection(candidates.begin(), candidates.end(), other.begin(), other.end(),
                            std::back_inserter(common));
      candidates = std::move(common);
    }
    if (candidates.empty()) {
      std::ostringstream message;
      message << mesh.source << ": boundary element " << facets.tags[f] << " ("
              << nameOf(facets.type) << ") is not a face of any " << mesh.dimension
              << "D element; the group must lie on the mesh's boundary";
      throw DataError(message.str());
    }
    const auto& cellBlock = mesh.cells[candidates[0].first];
    cellCoordinates(mesh, cellBlock, candidates[0].second, X);
    const Eigen::VectorXd cellCentre = X.colwise().mean();
    cellCoordinates(mesh, facets, f, x);
    const Eigen::VectorXd facetCentre = x.colwise().mean();
    Eigen::Vector3d centreXi = Eigen::Vector3d::Zero();
    for (int a = 0; a < corners; ++a) centreXi += facetReference.node(a) / corners;
    facetNormal(facetReference, x, centreXi, N, area);
    signs[f] = area.dot(facetCentre - cellCentre) >= 0 ? 1 : -1;
  }
  return signs;
}

} // namespace systole::fem
