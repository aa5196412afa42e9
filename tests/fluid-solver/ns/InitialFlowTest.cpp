// initial: {velocity, pressure}: the flow at t = 0. A uniform flow U in a channel whose top and
// bottom are symmetry planes (slip) and whose inlet imposes a uniform U(t) is an exact discrete
// solution for both elements at every step: u = U(t_n) everywhere and, from ρ du/dt = −∂p/∂x with
// p = 0 at the traction-free outlet, the linear pressure p(x) = ρ D_n (L − x), where D_n is the
// scheme's derivative of the inlet values — BDF1 (U_1 − U_0)/Δt at the first step, U_0 the
// INITIAL field, then BDF2 (3 U_n − 4 U_(n−1) + U_(n−2))/(2Δt), whose first use reaches back to
// U_0 again. So the inlet pressure tells whether the first step started from the initial field
// with BDF1 and whether BDF2 then took it as its older level; an inlet equal to the initial flow
// must leave it unchanged (u = U, p = 0) to round-off. Checked with Taylor–Hood + Newton, and
// Taylor–Hood and P1–P1 with semi-implicit steps (convected by the initial field at the first).
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <utility>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

constexpr double kLength = 1.0, kHeight = 0.4, kRho = 1.2, kMu = 0.01, kDt = 0.01;

NavierStokesSettings uniformChannel(FlowElement element, Linearization linearization,
                                    const std::vector<double>& inletValues, double initial) {
  NavierStokesSettings settings;
  settings.element = element;
  settings.linearization = linearization;
  settings.scheme = TimeScheme::Bdf2;
  settings.density = kRho;
  settings.viscosity = kMu;
  BoundaryCondition in = test::inlet("inlet", 1.0, BoundaryCondition::Profile::Uniform);
  in.time.kind = TimeFunction::Kind::Table; // U(t_n) = inletValues[n], exactly at the step times
  for (std::size_t n = 0; n < inletValues.size(); ++n) in.time.times.push_back(n * kDt);
  in.time.values = inletValues;
  settings.boundaries = {in, test::condition("top", Kind::Symmetry),
                         test::condition("bottom", Kind::Symmetry),
                         test::condition("outlet", Kind::TractionFree)};
  settings.initialVelocity = Eigen::Vector3d(initial, 0, 0);
  settings.initialPressure = 7.0; // not a state of incompressible flow: the first step replaces it
  return settings;
}

} // namespace

TEST_CASE("Initial flow: a uniform start stays uniform, and the first steps use it (BDF1, BDF2)") {
  const FluidMesh mesh = test::channel2d(kLength, kHeight, 0.08);
  const std::vector<std::pair<FlowElement, Linearization>> variants{
      {FlowElement::TaylorHood, Linearization::Newton},
      {FlowElement::TaylorHood, Linearization::SemiImplicit},
      {FlowElement::StabilizedP1, Linearization::SemiImplicit}};
  for (const auto& [element, linearization] : variants) {
    const std::string name =
        std::string(element == FlowElement::TaylorHood ? "taylor-hood" : "p1p1") +
        (linearization == Linearization::Newton ? " newton" : " semi-implicit");
    INFO(name);
    {
      // The inlet matches the initial field: nothing may change.
      NavierStokesSolver solver(mesh, uniformChannel(element, linearization, {10, 10, 10, 10}, 10.0));
      CHECK(solver.state().velocity.row(0).minCoeff() == 10.0);
      CHECK(solver.state().velocity.row(1).cwiseAbs().maxCoeff() == 0.0);
      CHECK(solver.state().pressure.minCoeff() == 7.0);
      CHECK(solver.state().pressure.maxCoeff() == 7.0);
      for (int n = 0; n < 3; ++n) solver.step(kDt);
      const Eigen::Matrix3Xd& u = solver.state().velocity;
      const double du = std::max((u.row(0).array() - 10.0).abs().maxCoeff(),
                                 u.row(1).cwiseAbs().maxCoeff());
      const double p = solver.state().pressure.cwiseAbs().maxCoeff();
      std::printf("%s, uniform 10 m/s for 3 steps: max |u - U| %.2e m/s, max |p| %.2e Pa\n",
                  name.c_str(), du, p);
      CHECK(du <= 1e-12 * 10.0);
      CHECK(p <= 1e-12 * kRho * 100.0);
    }
    // A start from 10 m/s into an inlet at 10.5, 11.5, 12 m/s.
    const std::vector<double> inlet{10, 10.5, 11.5, 12};
    NavierStokesSolver solver(mesh, uniformChannel(element, linearization, inlet, 10.0));
    const std::vector<double> derivative{(inlet[1] - 10.0) / kDt,
                                         (3 * inlet[2] - 4 * inlet[1] + 10.0) / (2 * kDt),
                                         (3 * inlet[3] - 4 * inlet[2] + inlet[1]) / (2 * kDt)};
    for (int n = 0; n < 3; ++n) {
      solver.step(kDt);
      const Eigen::Matrix3Xd& u = solver.state().velocity;
      const double du = std::max((u.row(0).array() - inlet[n + 1]).abs().maxCoeff(),
                                 u.row(1).cwiseAbs().maxCoeff());
      const double expected = kRho * derivative[n] * kLength;
      const double inletPressure = *solver.pressureAt({0.0, 0.2, 0});
      std::printf("%s, step %d: max |u - U(t)| %.2e, inlet pressure %.12g (rho D L = %.12g)\n",
                  name.c_str(), n + 1, du, inletPressure, expected);
      CHECK(du <= 1e-12 * inlet[n + 1]);
      for (double x : {0.0, 0.3, 0.7, 1.0})
        CHECK(*solver.pressureAt({x, 0.13, 0}) ==
              Approx(kRho * derivative[n] * (kLength - x)).margin(1e-9 * expected));
    }
  }
}

TEST_CASE("Initial flow: the scene key initial, and a z velocity on a 2D mesh is refused") {
  const auto settings = test::readSettings("  density: 1\n  viscosity: 1\n"
                                           "  boundaries: {top: {type: wall}}\n"
                                           "  initial: {velocity: [10, 0, 0], pressure: 3}\n");
  CHECK(settings.flow.initialVelocity == Eigen::Vector3d(10, 0, 0));
  CHECK(settings.flow.initialPressure == 3.0);
  CHECK(test::readSettings("  density: 1\n  viscosity: 1\n  boundaries: {top: {type: wall}}\n")
            .flow.initialVelocity.isZero());
  CHECK_THROWS_WITH(test::readSettings("  density: 1\n  viscosity: 1\n"
                                       "  boundaries: {top: {type: wall}}\n"
                                       "  initial: {velocity: [10, 0]}\n"),
                    Catch::Contains("settings.initial.velocity: give the uniform initial velocity"));
  CHECK_THROWS_WITH(test::readSettings("  density: 1\n  viscosity: 1\n"
                                       "  boundaries: {top: {type: wall}}\n"
                                       "  initial: {velocty: [10, 0, 0]}\n"),
                    Catch::Contains("velocty"));
  NavierStokesSettings bad =
      uniformChannel(FlowElement::TaylorHood, Linearization::Newton, {1, 1}, 1.0);
  bad.initialVelocity.z() = 2.0;
  CHECK_THROWS_WITH(NavierStokesSolver(test::channel2d(1, 0.4, 0.2), bad),
                    Catch::Contains("initial velocity has z = 2") && Catch::Contains("2D mesh"));
}
