// Newton's first iterate (NavierStokesSolver::step): a step repeated from its start, as the next
// implicit coupling iteration of a window does, starts from the last answer. Only the iteration
// count may change.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

using namespace systole::fluid::ns;

TEST_CASE("Newton: a repeated step starts from its last answer") {
  NavierStokesSettings settings;
  settings.density = 1000.0;
  settings.viscosity = 1.0;
  using Kind = BoundaryCondition::Kind;
  BoundaryCondition in = test::inlet("inlet", 1.5, BoundaryCondition::Profile::Parabolic);
  in.time.kind = TimeFunction::Kind::Ramp;
  in.time.duration = 0.02;
  settings.boundaries = {in, test::condition("walls", Kind::Wall),
                         test::condition("cylinder", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  const FluidMesh mesh = test::cylinderChannel(0.05, 0.01);
  NavierStokesSolver solver(mesh, settings);
  NavierStokesSolver fresh(mesh, settings); // the same steps, none repeated
  for (int n = 0; n < 4; ++n) {
    solver.step(2e-3);
    fresh.step(2e-3);
  }
  // The same step again from its start: its answer is the starting point, one update confirms it.
  const FlowState start = solver.state();
  const StepReport first = solver.step(2e-3);
  const FlowState answer = solver.state();
  solver.setState(start);
  const StepReport again = solver.step(2e-3);
  CHECK(first.nonlinearIterations >= 2);
  CHECK(again.nonlinearIterations == 1);
  const double scale = answer.velocity.cwiseAbs().maxCoeff();
  CHECK((solver.state().velocity - answer.velocity).cwiseAbs().maxCoeff() <= 1e-10 * scale);
  // Against the unrepeated steps: the same flow to the tolerance.
  fresh.step(2e-3);
  CHECK((solver.state().velocity - fresh.state().velocity).cwiseAbs().maxCoeff() <= 1e-8 * scale);
  const double pressure = fresh.state().pressure.cwiseAbs().maxCoeff();
  CHECK((solver.state().pressure - fresh.state().pressure).cwiseAbs().maxCoeff() <= 1e-8 * pressure);
}
