// Shape functions checked against gmsh's own basis (node order and values must agree, since the
// meshes come from gmsh) and against the partition of unity.
#include "common/fem/GmshMesh.hpp"
#include "common/fem/ReferenceElement.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

#include <cmath>
#include <random>

using namespace systole::fem;

namespace {
const std::vector<CellType> allTypes{CellType::Line2, CellType::Line3, CellType::Tri3,
                                     CellType::Tri6,  CellType::Quad4, CellType::Quad8,
                                     CellType::Quad9, CellType::Tet4,  CellType::Tet10,
                                     CellType::Hex8,  CellType::Hex20, CellType::Hex27};
} // namespace

TEST_CASE("shape functions match gmsh's basis, node order included") {
  ensureGmsh();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (CellType type : allTypes) {
    INFO(nameOf(type));
    const auto& ref = ReferenceElement::of(type);
    const int n = ref.nodeCount(), dim = ref.dimension();
    // Node coordinates as gmsh reports them.
    std::string name;
    int gdim, order, nodes, primary;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(gmshTypeOf(type), name, gdim, order, nodes, local,
                                            primary);
    REQUIRE(nodes == n);
    for (int a = 0; a < n; ++a)
      for (int k = 0; k < dim; ++k) CHECK(ref.node(a)[k] == Approx(local[a * dim + k]).margin(1e-14));
    // Values and gradients at random points inside the reference cell.
    std::vector<double> points;
    for (int p = 0; p < 5; ++p) {
      double x[3] = {unit(random), unit(random), unit(random)};
      const bool simplex = shapeOf(type) == Shape::Triangle || shapeOf(type) == Shape::Tetrahedron;
      if (simplex) {
        const double s = x[0] + x[1] + (dim == 3 ? x[2] : 0.0);
        if (s > 1) for (double& v : x) v /= 1.01 * s;
      } else {
        for (double& v : x) v = 2 * v - 1;
      }
      for (int k = 0; k < 3; ++k) points.push_back(k < dim ? x[k] : 0.0);
    }
    int components, orientations;
    std::vector<double> values, gradients;
    gmsh::model::mesh::getBasisFunctions(gmshTypeOf(type), points, "Lagrange", components, values,
                                         orientations);
    gmsh::model::mesh::getBasisFunctions(gmshTypeOf(type), points, "GradLagrange", components,
                                         gradients, orientations);
    Eigen::VectorXd N;
    Eigen::MatrixXd dN;
    for (int p = 0; p < 5; ++p) {
      ref.evaluate(&points[3 * p], N, dN);
      CHECK(N.sum() == Approx(1.0).epsilon(1e-13)); // partition of unity
      for (int a = 0; a < n; ++a) {
        CHECK(N[a] == Approx(values[p * n + a]).margin(1e-12));
        for (int k = 0; k < dim; ++k)
          CHECK(dN(a, k) == Approx(gradients[(p * n + a) * 3 + k]).margin(1e-12));
      }
    }
  }
}

TEST_CASE("shape functions are nodal: N_a(x_b) = delta_ab") {
  for (CellType type : allTypes) {
    INFO(nameOf(type));
    const auto& ref = ReferenceElement::of(type);
    Eigen::VectorXd N;
    Eigen::MatrixXd dN;
    for (int b = 0; b < ref.nodeCount(); ++b) {
      ref.evaluate(ref.node(b).data(), N, dN);
      for (int a = 0; a < ref.nodeCount(); ++a) CHECK(N[a] == Approx(a == b ? 1.0 : 0.0).margin(1e-14));
    }
  }
}
