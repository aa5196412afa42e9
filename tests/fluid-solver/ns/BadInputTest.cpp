// Bad inputs give one clear error naming the object, never a crash: a boundary condition on a
// missing physical group, an unreadable mesh file, a cell inverted by the mesh motion.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "common/Error.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

TEST_CASE("Bad input: a missing physical group is named with the groups that exist") {
  NavierStokesSettings settings;
  settings.boundaries = {test::condition("inflow", Kind::Wall)};
  CHECK_THROWS_WITH(NavierStokesSolver(test::channel2d(1, 1, 0.5), settings),
                    Catch::Contains("no boundary physical group 'inflow'") &&
                        Catch::Contains("bottom, inlet, outlet, top"));
}

TEST_CASE("Bad input: an unreadable mesh file is a configuration error naming the path") {
  CHECK_THROWS_AS(readGmshFile("/nonexistent/fluid.msh"), systole::ConfigError);
  CHECK_THROWS_WITH(readGmshFile("/nonexistent/fluid.msh"), Catch::Contains("/nonexistent/fluid.msh"));
}

TEST_CASE("Bad input: a step onto an inverted mesh names the step and the cell") {
  NavierStokesSettings settings;
  settings.boundaries = {test::condition("top", Kind::Wall), test::condition("bottom", Kind::Wall),
                         test::condition("inlet", Kind::Wall), test::condition("outlet", Kind::Wall)};
  NavierStokesSolver solver(test::channel2d(1, 1, 0.5), settings);
  Eigen::Matrix3Xd flipped = solver.state().vertices;
  flipped.row(1) *= -1.0; // mirror: every cell inverted
  CHECK_THROWS_WITH(solver.step(0.1, flipped), Catch::Contains("cell 0 is inverted") &&
                                                   Catch::Contains("at step 1"));
  CHECK(solver.state().step == 0); // the failed step left the state untouched
}
