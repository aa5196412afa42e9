// linear-solver lagged-lu (PetscLinearSolver.hpp): GMRES on the current matrix, preconditioned by
// the LU of an earlier one. Its Taylor–Hood answers equal the direct solve's to the nonlinear
// tolerance, with far fewer factorizations; a matrix that changes a lot is refactored.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/FluidRunner.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"
#include "fluid-solver/ns/PetscLinearSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <numeric>

using namespace systole;
using namespace systole::fluid::ns;

namespace {

// Transient flow past the Turek–Hron cylinder and bar at Re ≈ 100 (the FSI3 fluid), BDF2.
NavierStokesSettings turekHron(LinearSolverKind kind) {
  NavierStokesSettings settings;
  settings.density = 1000.0;
  settings.viscosity = 1.0;
  settings.linear.kind = kind;
  using Kind = BoundaryCondition::Kind;
  BoundaryCondition in = test::inlet("inlet", 3.0, BoundaryCondition::Profile::Parabolic);
  in.time.kind = TimeFunction::Kind::Ramp;
  in.time.duration = 0.05;
  settings.boundaries = {in, test::condition("walls", Kind::Wall),
                         test::condition("cylinder", Kind::Wall), test::condition("bar", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  return settings;
}

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

} // namespace

TEST_CASE("Lagged LU: the direct solve's Taylor-Hood answers with fewer factorizations") {
  const FluidMesh mesh = test::turekHronChannel(0.04, 0.01);
  NavierStokesSolver direct(mesh, turekHron(LinearSolverKind::Direct));
  NavierStokesSolver lagged(mesh, turekHron(LinearSolverKind::LaggedLu));
  // The bar's free end moves a little each step, and each step is repeated once from its start
  // with a slightly different motion, as an implicit coupling iteration would.
  const auto& bar = mesh.boundaryVertices("bar");
  int directFactorizations = 0, laggedFactorizations = 0, newton = 0, gmres = 0;
  const double dt = 2e-3;
  for (int n = 1; n <= 12; ++n) {
    for (double trial : {0.9, 1.0}) {
      Eigen::Matrix3Xd vertices = mesh.points;
      for (const int v : bar) {
        const double along = (mesh.points(0, v) - 0.25) / 0.35; // 0 at the cylinder, 1 at the tip
        vertices(1, v) += trial * 2e-4 * n * along * along;
      }
      const FlowState directStart = direct.state(), laggedStart = lagged.state();
      const StepReport d = direct.step(dt, vertices);
      const StepReport l = lagged.step(dt, vertices);
      directFactorizations += d.factorizations;
      laggedFactorizations += l.factorizations;
      newton += l.nonlinearIterations;
      gmres += l.linearIterations;
      if (trial < 1.0) {
        direct.setState(directStart);
        lagged.setState(laggedStart);
      }
    }
    // The nonlinear tolerance is 1e-10 relative: both stop within it of the same solution.
    CHECK(relativeDifference(lagged.state().velocity, direct.state().velocity) <= 1e-8);
    CHECK(relativeDifference(lagged.state().pressure, direct.state().pressure) <= 1e-8);
  }
  std::printf("lagged LU, Turek-Hron channel (%d unknowns), 24 solves: %d factorizations "
              "(direct %d), %.1f GMRES iterations per Newton iteration\n",
              lagged.unknownCount(), laggedFactorizations, directFactorizations,
              double(gmres) / newton);
  CHECK(laggedFactorizations * 5 <= directFactorizations);
}

TEST_CASE("Lagged LU: a matrix that changes a lot is refactored, a small change is not") {
  // A 1D Laplacian-like tridiagonal system: a small shift of the diagonal keeps the factors,
  // scaling the off-diagonals by 50 needs new ones; every answer solves its own matrix.
  const int n = 400;
  auto pattern = std::make_shared<fem::SparsityPattern>();
  pattern->rows = n;
  pattern->rowStart.push_back(0);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) pattern->columns.push_back(j);
    pattern->rowStart.push_back(static_cast<int>(pattern->columns.size()));
  }
  fem::SparseMatrix matrix(pattern);
  const auto fill = [&](double diagonal, double offDiagonal) {
    for (int i = 0; i < n; ++i)
      for (int k = pattern->rowStart[i]; k < pattern->rowStart[i + 1]; ++k)
        matrix.values()[k] = pattern->columns[k] == i ? diagonal : offDiagonal;
  };
  LinearSolverSettings settings;
  settings.kind = LinearSolverKind::LaggedLu;
  PetscLinearSolver solver(settings, n);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  Eigen::VectorXd x, product;
  const auto solve = [&] {
    solver.solve(matrix, b, x);
    matrix.multiply(x, product);
    CHECK((product - b).norm() <= 1e-9 * b.norm());
    return solver.factorizations();
  };
  fill(3.0, -1.0);
  CHECK(solve() == 1);
  fill(3.001, -1.0);
  CHECK(solve() == 1); // kept
  fill(3.0, -50.0);
  CHECK(solve() == 2); // GMRES gave up within the allowed iterations: refactored at once
  fill(3.0, -50.01);
  CHECK(solve() == 2);
}

TEST_CASE("Lagged LU: the scene key, and the default of Taylor-Hood on triangles") {
  const std::string walls = "  density: 1\n  viscosity: 1\n  boundaries: {wall: {type: wall}}\n";
  CHECK(test::readSettings(walls + "  linear-solver: lagged-lu\n").flow.linear.kind ==
        LinearSolverKind::LaggedLu);
  const FluidRunner taylorHood(test::readSettings(walls), test::box(2, 0.25));
  CHECK(taylorHood.settings().flow.linear.kind == LinearSolverKind::LaggedLu);
  const FluidRunner p1(test::readSettings(walls + "  element: p1p1\n"), test::box(2, 0.25));
  CHECK(p1.settings().flow.linear.kind == LinearSolverKind::Direct);
  const FluidRunner given(test::readSettings(walls + "  linear-solver: direct\n"), test::box(2, 0.25));
  CHECK(given.settings().flow.linear.kind == LinearSolverKind::Direct);
}
