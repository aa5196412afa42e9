// Turek & Hron (2006) CFD1: steady flow at Re = 20 past the cylinder with the elastic bar held
// rigid (channel 2.5 × 0.41, ρ = 1000, ν = 1e-3, Ū = 0.2). Reference forces on cylinder plus bar:
// drag 14.29 N/m, lift 1.119 N/m. Tolerance 1 % as the issue asks.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

TEST_CASE("Turek-Hron CFD1: drag and lift on cylinder and rigid bar within 1 percent") {
  NavierStokesSettings settings;
  settings.scheme = TimeScheme::Steady;
  settings.density = 1000.0;
  settings.viscosity = 1.0; // μ = ρ ν
  settings.boundaries = {test::inlet("inlet", 0.3, BoundaryCondition::Profile::Parabolic),
                         test::condition("walls", Kind::Wall), test::condition("cylinder", Kind::Wall),
                         test::condition("bar", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  NavierStokesSolver solver(test::turekHronChannel(0.02, 0.003), settings);
  const StepReport report = solver.solveSteady();
  const Eigen::Vector3d force = solver.force({"cylinder", "bar"});
  std::printf("Turek-Hron CFD1: %d unknowns, %d Newton iterations, %.2f s: drag %.4f (ref 14.29), "
              "lift %.4f (ref 1.119)\n", solver.unknownCount(), report.nonlinearIterations,
              report.seconds, force.x(), force.y());
  CHECK(force.x() == Approx(14.29).epsilon(0.01));
  CHECK(force.y() == Approx(1.119).epsilon(0.01));
}
