// The linear solvers on an assembled Poisson problem with a known solution: CHOLMOD and three
// PETSc configurations must reproduce x from b = A x.
#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/GmshMesh.hpp"
#include "common/fem/LinearSolver.hpp"
#include "common/fem/Quadrature.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

using namespace systole::fem;

namespace {

// Stiffness of -Δ + 1 (SPD) with P2 triangles on a unit square.
SparseMatrix poissonMatrix() {
  ensureGmsh();
  gmsh::clear();
  gmsh::model::add("poisson");
  gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.05);
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(2);
  const Mesh mesh = meshFromGmshModel("poisson");
  gmsh::clear();
  SparseMatrix A(SparsityPattern::fromCells(mesh.nodeCount(), mesh.cells, 1));
  Eigen::MatrixXd X, G;
  Eigen::VectorXd N;
  for (const auto& block : mesh.cells) {
    const auto& ref = ReferenceElement::of(block.type);
    const auto& rule = quadratureRule(shapeOf(block.type), 4);
    std::vector<int> dofs(block.nodesPerCell());
    for (int c = 0; c < block.size(); ++c) {
      cellCoordinates(mesh, block, c, X);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs.size(), dofs.size());
      for (int q = 0; q < rule.size(); ++q) {
        const double dV = rule.weights[q] * physicalGradients(ref, X, rule.points[q], N, G);
        K += dV * (G * G.transpose() + N * N.transpose());
      }
      for (int a = 0; a < block.nodesPerCell(); ++a) dofs[a] = block.cell(c)[a];
      A.add(dofs, K);
    }
  }
  return A;
}

} // namespace

TEST_CASE("CHOLMOD and PETSc solve an SPD system to its known solution") {
  const SparseMatrix A = poissonMatrix();
  Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0), b, x;
  A.multiply(exact, b);
  for (const auto& [kind, options] : std::vector<std::pair<std::string, std::string>>{
           {"cholmod", ""},
           {"petsc", "-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg -ksp_rtol 1e-12"},
           {"petsc", "-ksp_type gmres -pc_type hypre -ksp_rtol 1e-12"},
           {"petsc", "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"}}) {
    INFO(kind << " " << options);
    auto solver = makeLinearSolver({kind, options, 1e-12});
    solver->setOperator(A);
    solver->solve(b, x);
    // Direct solvers: round-off only; CG/GMRES at rtol 1e-12 on a condition number ~1e4: 1e-7.
    CHECK((x - exact).norm() / exact.norm() < 1e-7);
    // The second solve with the same operator reuses the factorization / preconditioner.
    solver->setOperator(A);
    solver->solve(2 * b, x);
    CHECK((x - 2 * exact).norm() / exact.norm() < 2e-7);
  }
}

TEST_CASE("an unknown solver kind and an indefinite matrix are clear errors") {
  CHECK_THROWS_WITH(makeLinearSolver({"umfpack", "", 1e-8}), Catch::Contains("umfpack"));
  SparseMatrix A = poissonMatrix();
  for (double& v : A.values()) v = -v;
  auto solver = makeLinearSolver({"cholmod", "", 1e-8});
  CHECK_THROWS_WITH(solver->setOperator(A), Catch::Contains("not positive definite"));
}
