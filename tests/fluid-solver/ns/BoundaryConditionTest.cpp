// Boundary conditions against analytic answers, on 2D channel flows that Taylor–Hood P2–P1
// represents exactly (quadratic velocity, linear pressure), so the tolerances are solver ones.
//  (a) Symmetry plane: pressure-driven Poiseuille flow in a channel of height H equals, on
//      y ≤ H/2, the flow in the half channel with a symmetry plane at y = H/2: the analytic
//      u = Δp / (2 μ L) y (H − y), and the half channel carries half the flow.
//  (b) Resistance outlet: with a parabolic inflow of flow rate Q, the outlet pressure becomes
//      p = p0 + R Q (fully developed flow: μ ∂u/∂n = 0 there) and the inlet pressure adds the
//      Poiseuille drop 12 μ L Q / H³.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

BoundaryCondition pressureInlet(double p) {
  BoundaryCondition c = test::condition("inlet", Kind::PressureInlet);
  c.time.kind = TimeFunction::Kind::Constant;
  c.time.value = p;
  return c;
}

// Largest deviation of the velocity from pressure-driven Poiseuille flow of a channel of height
// `height` (walls at y = 0 and y = height), over every P2 node of the solver's mesh.
double poiseuilleError(const NavierStokesSolver& solver, double dp, double mu, double length,
                       double height) {
  const Eigen::Matrix3Xd x = solver.space().nodePositions(solver.state().vertices);
  double error = 0.0;
  for (int node = 0; node < x.cols(); ++node) {
    const double y = x(1, node);
    const Eigen::Vector3d exact(dp / (2 * mu * length) * y * (height - y), 0, 0);
    error = std::max(error, (solver.state().velocity.col(node) - exact).norm());
  }
  return error;
}

} // namespace

TEST_CASE("Symmetry plane: the half channel reproduces the full channel's Poiseuille flow") {
  const double length = 1.0, height = 0.4, mu = 0.01, dp = 0.2;
  const double centre = dp * height * height / (8 * mu * length);
  NavierStokesSettings settings;
  settings.model = FlowModel::NavierStokes;
  settings.scheme = TimeScheme::Steady;
  settings.density = 1.0;
  settings.viscosity = mu;
  settings.boundaries = {pressureInlet(dp), test::condition("outlet", Kind::TractionFree),
                         test::condition("bottom", Kind::Wall), test::condition("top", Kind::Wall)};
  NavierStokesSolver full(test::channel2d(length, height, 0.08), settings);
  full.solveSteady();
  CHECK(poiseuilleError(full, dp, mu, length, height) <= 1e-9 * centre);

  settings.boundaries[3] = test::condition("top", Kind::Symmetry); // the plane y = H/2
  NavierStokesSolver half(test::channel2d(length, height / 2, 0.04), settings);
  half.solveSteady();
  CHECK(poiseuilleError(half, dp, mu, length, height) <= 1e-9 * centre);
  // The centre line moves at the full channel's peak, and the half carries half the flow.
  CHECK(half.velocityAt({0.5, height / 2, 0})->x() == Approx(centre).epsilon(1e-9));
  const double q = dp * height * height * height / (12 * mu * length);
  CHECK(full.flowRate("outlet") == Approx(q).epsilon(1e-9));
  CHECK(half.flowRate("outlet") == Approx(q / 2).epsilon(1e-9));
  // Without the symmetry condition the top would be traction free and the flow would differ
  // (Stokes: the open top lets fluid in and out, which steady Navier–Stokes does not settle).
  settings.boundaries[3] = test::condition("top", Kind::TractionFree);
  settings.model = FlowModel::Stokes;
  NavierStokesSolver open(test::channel2d(length, height / 2, 0.04), settings);
  open.solveSteady();
  CHECK(poiseuilleError(open, dp, mu, length, height) > 1e-3 * centre);
}

TEST_CASE("Resistance outlet: the outlet pressure is p0 + R Q") {
  const double length = 1.0, height = 0.4, mu = 0.01, peak = 0.5;
  const double resistance = 3.0, p0 = 0.05;
  NavierStokesSettings settings;
  settings.model = FlowModel::Stokes;
  settings.scheme = TimeScheme::Bdf1;
  settings.density = 1.0;
  settings.viscosity = mu;
  BoundaryCondition outlet = test::condition("outlet", Kind::Resistance);
  outlet.resistance = resistance;
  outlet.referencePressure = p0;
  settings.boundaries = {test::inlet("inlet", peak, BoundaryCondition::Profile::Parabolic), outlet,
                         test::condition("bottom", Kind::Wall), test::condition("top", Kind::Wall)};
  NavierStokesSolver solver(test::channel2d(length, height, 0.08), settings);
  // ρ H² / (μ Δt) = 1.6e-3: each step takes the flow that much closer to steady; the outlet
  // pressure lags one step behind Q (explicit coupling of the lumped model).
  for (int n = 0; n < 8; ++n) solver.step(1e4);
  const double q = 2.0 / 3.0 * peak * height;
  CHECK(solver.flowRate("outlet") == Approx(q).epsilon(1e-9));
  const double outletPressure = p0 + resistance * q;
  for (double y : {0.0, 0.1, 0.2, 0.3, 0.4})
    CHECK(*solver.pressureAt({length, y, 0}) == Approx(outletPressure).epsilon(1e-8));
  const double drop = 12 * mu * length * q / (height * height * height);
  CHECK(*solver.pressureAt({0.0, 0.2, 0}) == Approx(outletPressure + drop).epsilon(1e-8));
}
