// The node-blocked Jacobian of the P1–P1 element (BlockMatrix, assembled in place and factorized
// by PETSc for linear-solver ilu): its products and Dirichlet rows against a dense reference, and
// the semi-implicit pipe flow's wall force and Krylov counts against MUMPS under refinement.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/BlockMatrix.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

using namespace systole::fluid::ns;

TEST_CASE("Block matrix: product, identity rows and saved rows match a dense matrix") {
  // A path of 7 nodes plus one long-range coupling (0–5), 4 fields per node: the reordering
  // (reverse Cuthill–McKee) must not change the operator.
  const int nodes = 7, fields = 4, n = nodes * fields;
  std::vector<std::vector<int>> neighbours(nodes);
  for (int a = 0; a < nodes; ++a)
    for (int b = std::max(0, a - 1); b <= std::min(nodes - 1, a + 1); ++b) neighbours[a].push_back(b);
  neighbours[0].push_back(5);
  neighbours[5].insert(neighbours[5].begin(), 0);
  BlockMatrix blocks(neighbours, fields);
  std::vector<int> seen(nodes, 0);
  for (int a = 0; a < nodes; ++a) seen.at(blocks.position(a)) += 1;
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; })); // a permutation

  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  const int F = fields;
  for (int a = 0; a < nodes; ++a)
    for (const int b : neighbours[a]) {
      double* block = blocks.values() + static_cast<std::size_t>(blocks.block(a, b)) * F * F;
      for (int f = 0; f < F; ++f)
        for (int g = 0; g < F; ++g) {
          const double v = value(random);
          block[g * F + f] += v; // column-major block: (row field f, column field g)
          dense(f * nodes + a, g * nodes + b) += v;
        }
    }
  CHECK_THROWS(blocks.block(0, 3));
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = value(random);
  Eigen::VectorXd y;
  blocks.multiply(x, y);
  CHECK((y - dense * x).cwiseAbs().maxCoeff() <= 1e-14 * n);

  // Dirichlet rows: saved first, then identity; the saved copy still gives the raw product.
  const std::vector<int> fixed{2 * nodes + 0, 0 * nodes + 5, 3 * nodes + 6};
  std::vector<double> saved;
  for (const int row : fixed) blocks.appendRow(row, saved), blocks.setIdentityRow(row, 1.0);
  const double* row = saved.data();
  for (const int r : fixed) CHECK(std::abs(blocks.savedRowProduct(r, row, x) - dense.row(r).dot(x)) <= 1e-14 * n);
  CHECK(row == saved.data() + saved.size());
  Eigen::MatrixXd constrained = dense;
  for (const int r : fixed) constrained.row(r).setZero(), constrained(r, r) = 1.0;
  blocks.multiply(x, y);
  CHECK((y - constrained * x).cwiseAbs().maxCoeff() <= 1e-14 * n);

  // Moving the values to other storage and back keeps them.
  std::vector<double> storage(blocks.valueCount());
  blocks.useStorage(storage.data());
  CHECK(blocks.values() == storage.data());
  blocks.detach();
  CHECK(blocks.values() != storage.data());
  blocks.multiply(x, y);
  CHECK((y - constrained * x).cwiseAbs().maxCoeff() <= 1e-14 * n);
}

namespace {
NavierStokesSettings pipeSettings(LinearSolverKind kind) {
  NavierStokesSettings settings = test::pipeFlow(kind, 1e-10);
  settings.element = FlowElement::StabilizedP1;
  settings.linearization = Linearization::SemiImplicit;
  return settings;
}
} // namespace

// The blocked ILU path keeps only the Dirichlet rows of the raw matrix for the wall force of a
// linear step; it must give MUMPS's force (the residual at the wall nodes) and flow.
TEST_CASE("P1-P1 ilu: wall force and flow of MUMPS; Krylov counts per mesh size") {
  std::vector<double> krylovPerStep;
  for (const double h : {0.3, 0.2, 0.15}) {
    NavierStokesSolver ilu(test::pipe3d(0.5, 1.0, h), pipeSettings(LinearSolverKind::Ilu));
    int krylov = 0;
    for (int n = 0; n < 4; ++n) krylov += ilu.step(0.01).linearIterations;
    krylovPerStep.push_back(krylov / 4.0);
    std::printf("P1-P1 ilu pipe h %.2f: %d unknowns, %.1f Krylov iterations per step\n", h,
                ilu.unknownCount(), krylovPerStep.back());
    if (h != 0.3) continue;
    NavierStokesSolver direct(test::pipe3d(0.5, 1.0, h), pipeSettings(LinearSolverKind::Direct));
    for (int n = 0; n < 4; ++n) direct.step(0.01);
    const Eigen::Vector3d f = direct.force({"wall"}), g = ilu.force({"wall"});
    REQUIRE(f.norm() > 0);
    CHECK((f - g).norm() <= 1e-7 * f.norm());
    const double u = direct.state().velocity.cwiseAbs().maxCoeff();
    CHECK((ilu.state().velocity - direct.state().velocity).cwiseAbs().maxCoeff() <= 1e-7 * u);
  }
  // ILU(0) is not mesh-independent; the counts are measured here (and in bench/fluid), and only
  // bounded loosely: a jump would mean a broken ordering or a lost factorization.
  CHECK(krylovPerStep.back() <= 3.0 * krylovPerStep.front());
}
