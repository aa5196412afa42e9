// The linear solvers on an assembled Poisson problem with a known solution: CHOLMOD and three
// PETSc configurations must reproduce x from b = A x; UMFPACK and PETSc LU/GMRES also with a
// non-symmetric matrix (the Poisson matrix plus a convection-like skew part); symmetrize().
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
  CHECK_THROWS_WITH(makeLinearSolver({"superlu", "", 1e-8}), Catch::Contains("superlu"));
  SparseMatrix A = poissonMatrix();
  for (double& v : A.values()) v = -v;
  auto solver = makeLinearSolver({"cholmod", "", 1e-8});
  CHECK_THROWS_WITH(solver->setOperator(A), Catch::Contains("not positive definite"));
  // One negative pivot deep inside (CHOLMOD picks its simplicial factorization for this small
  // matrix: it must be LL', which fails there, not LDL', which would accept it).
  A = poissonMatrix();
  A.values()[A.pattern().find(A.rows() / 2, A.rows() / 2)] = -1;
  auto fresh = makeLinearSolver({"cholmod", "", 1e-8});
  CHECK_THROWS_WITH(fresh->setOperator(A), Catch::Contains("not positive definite"));
}

// -Δ + 1 plus a skew part S (S_ij = -S_ji on the pattern, not symmetric as a whole).
SparseMatrix nonSymmetricMatrix() {
  SparseMatrix A = poissonMatrix();
  const auto& p = A.pattern();
  for (int r = 0; r < p.rows; ++r)
    for (int k = p.rowStart[r]; k < p.rowStart[r + 1]; ++k)
      if (p.columns[k] != r) A.values()[k] += 0.3 * (p.columns[k] > r ? 1 : -1);
  return A;
}

TEST_CASE("UMFPACK and PETSc LU/GMRES solve a non-symmetric system to its known solution") {
  const SparseMatrix A = nonSymmetricMatrix();
  Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0), b, x;
  A.multiply(exact, b);
  for (const auto& [kind, options] : std::vector<std::pair<std::string, std::string>>{
           {"umfpack", ""},
           {"petsc", "-ksp_type gmres -ksp_gmres_restart 200 -pc_type ilu -ksp_rtol 1e-12"},
           {"petsc", "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"}}) {
    INFO(kind << " " << options);
    auto solver = makeLinearSolver({kind, options, 1e-12});
    solver->setOperator(A);
    solver->solve(b, x);
    CHECK((x - exact).norm() / exact.norm() < 1e-7);
    solver->setOperator(A); // the symbolic analysis is reused
    solver->solve(2 * b, x);
    CHECK((x - 2 * exact).norm() / exact.norm() < 2e-7);
  }
}

TEST_CASE("symmetrize keeps the symmetric part: (A + A^T)/2") {
  const SparseMatrix poisson = poissonMatrix();
  SparseMatrix A = nonSymmetricMatrix();
  A.symmetrize();
  double largest = 0;
  for (std::size_t k = 0; k < A.values().size(); ++k)
    largest = std::max(largest, std::abs(A.values()[k] - poisson.values()[k]));
  CHECK(largest < 1e-12);
}

TEST_CASE("two PETSc solvers in one process keep their options apart") {
  // Each KSP reads its options under its own prefix (petsc::Ksp): the LU solver, made second,
  // must not turn the CG solver into a direct one, nor CG's tolerance reach the LU solver.
  const SparseMatrix A = poissonMatrix();
  Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0), b, x;
  A.multiply(exact, b);
  auto cg = makeLinearSolver({"petsc", "-ksp_type cg -pc_type jacobi -ksp_rtol 1e-3", 1e-12});
  auto lu = makeLinearSolver({"petsc", "-ksp_type preonly -pc_type lu", 1e-12});
  cg->setOperator(A);
  lu->setOperator(A);
  lu->solve(b, x);
  CHECK(lu->lastIterations() == 1);
  CHECK((x - exact).norm() / exact.norm() < 1e-10);
  cg->solve(b, x);
  CHECK(cg->lastIterations() > 1);
  CHECK((x - exact).norm() / exact.norm() > 1e-8); // stopped at its own loose tolerance
}
