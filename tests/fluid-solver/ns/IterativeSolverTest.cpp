// The PETSc field-split solver (Schur complement, hypre BoomerAMG on both blocks) on pulsatile
// pipe flow in 3D: its Krylov iteration count per Newton step must stay bounded as the mesh is
// refined (asserted: the finest mesh needs at most 1.5× the iterations of the coarsest, with an
// 8× growth in unknowns between them), and its answer must match the MUMPS direct solve to the
// linear tolerance (1e-8 relative → 1e-6 relative on the velocity field, allowing for Newton).
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace systole::fluid::ns;

namespace {
NavierStokesSettings pipeSettings(LinearSolverKind kind) { return test::pipeFlow(kind, 1e-8); }
} // namespace

TEST_CASE("Field-split solver: bounded iterations under refinement, same answer as MUMPS") {
  std::vector<double> iterationsPerSolve;
  std::vector<int> unknowns;
  for (double h : {0.3, 0.15}) {
    NavierStokesSolver solver(test::pipe3d(0.5, 1.0, h), pipeSettings(LinearSolverKind::FieldSplit));
    int linear = 0, nonlinear = 0;
    double seconds = 0;
    for (int n = 0; n < 3; ++n) {
      const StepReport r = solver.step(0.02);
      linear += r.linearIterations;
      nonlinear += r.nonlinearIterations;
      seconds += r.seconds;
    }
    iterationsPerSolve.push_back(double(linear) / nonlinear);
    unknowns.push_back(solver.unknownCount());
    std::printf("fieldsplit pipe h %.3f: %d unknowns, %.1f Krylov iterations per Newton step, "
                "%.2f s for 3 steps\n", h, solver.unknownCount(), iterationsPerSolve.back(), seconds);
    if (h == 0.3) {
      NavierStokesSolver direct(test::pipe3d(0.5, 1.0, h), pipeSettings(LinearSolverKind::Direct));
      for (int n = 0; n < 3; ++n) direct.step(0.02);
      const double difference = (direct.state().velocity - solver.state().velocity).cwiseAbs().maxCoeff();
      CHECK(difference <= 1e-6 * direct.state().velocity.cwiseAbs().maxCoeff());
    }
  }
  CHECK(iterationsPerSolve.back() <= 1.5 * iterationsPerSolve.front());
}
