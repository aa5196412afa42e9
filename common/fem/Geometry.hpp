#pragma once
// Isoparametric geometry of one cell: node coordinates, Jacobians, physical gradients, and the
// outward normals/measure of facets. dim is the mesh dimension; a facet lives in dim-1.
#include "common/fem/Mesh.hpp"
#include "common/fem/ReferenceElement.hpp"

#include <Eigen/Dense>

namespace systole::fem {

/// X (nodeCount × dim): the reference (undeformed) coordinates of cell c of `block`.
void cellCoordinates(const Mesh& mesh, const CellBlock& block, int c, Eigen::MatrixXd& X);

/// det(dX/dξ) of a cell of full dimension at ξ.
double jacobianDeterminant(const ReferenceElement& reference, const Eigen::MatrixXd& X,
                           const Eigen::Vector3d& xi);

/// At ξ: shape values N, physical gradients G (nodeCount × dim, row a = ∇_X N_a) and det J.
/// For cells of full dimension only (dim == reference.dimension()).
double physicalGradients(const ReferenceElement& reference, const Eigen::MatrixXd& X,
                         const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& G);

/// For a facet (dimension dim-1) with node coordinates x (nodeCount × dim): shape values N and
/// the area vector n·dA per unit reference measure, n = the facet's own orientation normal
/// (right-hand rule on its node order; for a line in 2D, the tangent rotated clockwise).
void facetNormal(const ReferenceElement& reference, const Eigen::MatrixXd& x,
                 const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::VectorXd& areaVector);

/// +1 or -1 per facet of `facets` so that sign × facetNormal points out of the mesh: found from
/// the cell that holds the facet's corners. Throws DataError naming the facet (by gmsh tag) when
/// no cell holds it (a group that is not on the boundary of the mesh's cells).
std::vector<int> outwardSigns(const Mesh& mesh, const CellBlock& facets);

} // namespace systole::fem
