// Schäfer & Turek (1996) benchmark 2D-1: steady flow at Re = 20 around a cylinder in a channel,
// solved with Newton; drag, lift and pressure difference against the reference values of
// John & Matthies (2001), computed on very fine meshes (5.57953523384, 0.010618948146,
// 0.11752016697). Tolerance 1 %, as the issue asks; on this mesh the measured errors are far
// smaller (printed), so a regression in the element, the Newton Jacobian or the force evaluation
// breaks the test.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace systole::fluid::ns;

TEST_CASE("Schaefer-Turek 2D-1: drag, lift and pressure difference within 1 percent") {
  NavierStokesSettings settings;
  settings.model = FlowModel::NavierStokes;
  settings.scheme = TimeScheme::Steady;
  settings.density = 1.0;
  settings.viscosity = 1e-3;
  using Kind = BoundaryCondition::Kind;
  settings.boundaries = {test::inlet("inlet", 0.3, BoundaryCondition::Profile::Parabolic),
                         test::condition("walls", Kind::Wall), test::condition("cylinder", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  NavierStokesSolver solver(test::cylinderChannel(0.02, 0.003), settings);
  const StepReport report = solver.solveSteady();

  // Coefficients with mean velocity Ū = 2/3 · 0.3 = 0.2 and diameter D = 0.1: c = 2F/(ρ Ū² D).
  const Eigen::Vector3d force = solver.force({"cylinder"});
  const double drag = 2 * force.x() / (1.0 * 0.04 * 0.1);
  const double lift = 2 * force.y() / (1.0 * 0.04 * 0.1);
  const double dp = *solver.pressureAt({0.15, 0.2, 0}) - *solver.pressureAt({0.25, 0.2, 0});
  std::printf("Schaefer-Turek 2D-1: %d unknowns, %d Newton iterations, %.2f s: cD %.8f (ref "
              "5.57953523384), cL %.8f (0.010618948146), dp %.8f (0.11752016697)\n",
              solver.unknownCount(), report.nonlinearIterations, report.seconds, drag, lift, dp);
  CHECK(drag == Approx(5.57953523384).epsilon(0.01));
  CHECK(lift == Approx(0.010618948146).epsilon(0.01));
  CHECK(dp == Approx(0.11752016697).epsilon(0.01));
  CHECK(report.nonlinearIterations <= 8); // Newton converges quadratically from rest at Re 20
}
