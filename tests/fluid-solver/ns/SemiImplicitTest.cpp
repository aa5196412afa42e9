// The semi-implicit step (linearization semi-implicit: one linear solve per step, convected by
// the velocity extrapolated from the two previous levels) against the fully converged nonlinear
// step of the same element (Newton for Taylor–Hood, Picard for P1–P1) on a channel start-up flow
// at Re ≈ 40: extrapolation is second order, so the difference between the two must fall as
// Δt² (BDF2 keeps its order). A first-order extrapolation (u^n alone) or a wrong BDF2 weight
// would give a ratio near 2 instead of 4 when Δt halves (order 1 instead of 2).
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

// Velocity at t = 0.2 s after steps of dt.
Eigen::Matrix3Xd velocityAfter(FlowElement element, Linearization linearization, double dt) {
  NavierStokesSettings settings;
  settings.element = element;
  settings.linearization = linearization;
  settings.scheme = TimeScheme::Bdf2;
  settings.density = 1.0;
  settings.viscosity = 0.01;
  settings.nonlinearTolerance = 1e-12;
  settings.maxNonlinearIterations = 60;
  BoundaryCondition inlet = test::inlet("inlet", 1.0, BoundaryCondition::Profile::Parabolic);
  inlet.time.kind = TimeFunction::Kind::Sine; // starts from 0 smoothly, as the fluid at rest
  inlet.time.value = 0.0;
  inlet.time.amplitude = 1.0;
  inlet.time.period = 0.8;
  settings.boundaries = {inlet, test::condition("top", Kind::Wall),
                         test::condition("bottom", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  NavierStokesSolver solver(test::channel2d(1.0, 0.4, 0.1), settings);
  const int steps = static_cast<int>(std::lround(0.2 / dt));
  for (int n = 0; n < steps; ++n) solver.step(dt);
  return solver.state().velocity;
}

} // namespace

TEST_CASE("Semi-implicit steps differ from converged ones by O(dt^2) for both elements") {
  for (FlowElement element : {FlowElement::TaylorHood, FlowElement::StabilizedP1}) {
    const Linearization converged =
        element == FlowElement::TaylorHood ? Linearization::Newton : Linearization::Picard;
    std::vector<double> differences;
    const std::vector<double> steps{0.02, 0.01, 0.005, 0.0025};
    for (double dt : steps) {
      const Eigen::Matrix3Xd semi = velocityAfter(element, Linearization::SemiImplicit, dt);
      const Eigen::Matrix3Xd full = velocityAfter(element, converged, dt);
      differences.push_back((semi - full).cwiseAbs().maxCoeff() / full.cwiseAbs().maxCoeff());
      std::printf("%s: dt %.4f, semi-implicit vs converged, relative difference %.3e\n",
                  element == FlowElement::TaylorHood ? "taylor-hood" : "p1p1", dt,
                  differences.back());
    }
    // The order over the whole range: P1's single halvings scatter (measured 2.53, 1.43, 1.69;
    // Taylor–Hood 1.73, 1.89, 1.95), the fit over three halvings does not (1.88 and 1.86).
    const double order = std::log2(differences.front() / differences.back()) / (steps.size() - 1);
    std::printf("order %.2f\n", order);
    CHECK(order >= 1.7);
    CHECK(differences.back() < 1e-3);
  }
}
