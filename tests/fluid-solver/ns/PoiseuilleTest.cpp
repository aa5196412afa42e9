// Poiseuille flow. (a) In a 2D channel the exact solution is quadratic in y, which Taylor–Hood
// P2–P1 represents exactly: velocity to roundoff (1e-10 of the peak) and the pressure drop
// 8 μ Um L / H² to 1e-8, for Stokes and for Navier–Stokes (convection vanishes identically).
// (b) In a circular pipe (3D, tetrahedra) the error falls under refinement; straight-sided cells
// approximate the circular wall to O(h²), which bounds the L² velocity error at second order
// (the P2 interpolation order 3 is not reachable without curved cells). The measured order is
// asserted on two coarse meshes in CI (≥ 1.7) and on three in the long suite (≥ 1.9).
#include "tests/fluid-solver/ns/FlowErrors.hpp"
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

NavierStokesSettings channelSettings(FlowModel model, double peak) {
  NavierStokesSettings settings;
  settings.model = model;
  settings.scheme = TimeScheme::Steady;
  settings.density = 1.0;
  settings.viscosity = 0.01;
  settings.boundaries = {test::inlet("inlet", peak, BoundaryCondition::Profile::Parabolic),
                         test::condition("top", Kind::Wall), test::condition("bottom", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  return settings;
}

// L² norm of (u_h − u_exact) over the mesh, with u_exact = peak (1 − r²/R²) e_z.
double pipeError(const NavierStokesSolver& solver, double radius, double peak) {
  return test::velocityL2Error(solver, 6, [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(0, 0, peak * (1 - (x.x() * x.x() + x.y() * x.y()) / (radius * radius)));
  });
}

} // namespace

TEST_CASE("Poiseuille: a 2D channel flow is reproduced exactly by Taylor-Hood") {
  const double length = 1.0, height = 0.4, peak = 0.5, mu = 0.01;
  for (FlowModel model : {FlowModel::Stokes, FlowModel::NavierStokes}) {
    NavierStokesSolver solver(test::channel2d(length, height, 0.08), channelSettings(model, peak));
    solver.solveSteady();
    const Eigen::Matrix3Xd x = solver.space().nodePositions(solver.state().vertices);
    double error = 0.0;
    for (int node = 0; node < x.cols(); ++node) {
      const double y = x(1, node);
      const Eigen::Vector3d exact(4 * peak * y * (height - y) / (height * height), 0, 0);
      error = std::max(error, (solver.state().velocity.col(node) - exact).norm());
    }
    CHECK(error <= 1e-10 * peak);
    const double drop = 8 * mu * peak * length / (height * height);
    CHECK(*solver.pressureAt({0.0, 0.2, 0}) == Approx(drop).epsilon(1e-8));
  }
}

// L² errors on the pipe meshes of the given sizes; returns the order between the last two.
static double pipeOrder(const std::vector<double>& sizes) {
  const double radius = 0.5, length = 1.0, peak = 1.0;
  std::vector<double> errors;
  for (double h : sizes) {
    NavierStokesSettings settings;
    settings.model = FlowModel::Stokes;
    settings.scheme = TimeScheme::Steady;
    settings.viscosity = 0.01;
    settings.boundaries = {test::inlet("inlet", peak, BoundaryCondition::Profile::Parabolic),
                           test::condition("wall", Kind::Wall),
                           test::condition("outlet", Kind::TractionFree)};
    NavierStokesSolver solver(test::pipe3d(radius, length, h), settings);
    const StepReport report = solver.solveSteady();
    errors.push_back(pipeError(solver, radius, peak));
    std::printf("pipe Poiseuille h %.3f: %d cells, %d unknowns, L2 error %.3e, %.2f s\n", h,
                solver.mesh().cellCount(), solver.unknownCount(), errors.back(), report.seconds);
    if (errors.size() > 1) CHECK(errors.back() < errors[errors.size() - 2]);
  }
  const std::size_t n = sizes.size();
  const double order = std::log(errors[n - 2] / errors[n - 1]) / std::log(sizes[n - 2] / sizes[n - 1]);
  std::printf("pipe Poiseuille: measured L2 order %.2f\n", order);
  return order;
}

// Two coarse meshes (CI): measured order 1.86, still approaching 2 from below.
TEST_CASE("Poiseuille: pipe flow error decreases at second order under refinement") {
  CHECK(pipeOrder({0.3, 0.15}) >= 1.7);
}

// Three meshes (label long, ~2 min with MUMPS): measured 1.99 between the two finest.
TEST_CASE("Poiseuille: pipe flow second order on three meshes", "[.long]") {
  CHECK(pipeOrder({0.3, 0.15, 0.075}) >= 1.9);
}
