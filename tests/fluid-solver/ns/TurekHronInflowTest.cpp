// The Turek–Hron (2006) inflow, as a scene gives it: a parabolic velocity-inlet of peak 1.5 Ū on
// the 0.41 m inlet, ramped with time: {type: ramp, duration: 2}. The benchmark's inflow is
// u(0, y, t) = 1.5 Ū · 4 y (H − y)/H² · (1 − cos(π t/2))/2 for t < 2 s, without the factor after.
// Checked exactly (both are closed-form): the ramp at quarter points (a linear ramp would agree at
// the midpoint only), every inlet velocity node at t = 0.5 s and after the ramp, and the flow
// rate Ū H ramp(t), which Taylor–Hood's quadratic edges integrate exactly.
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::fluid::ns;

TEST_CASE("Turek-Hron inflow: the ramp and the parabolic profile on a 0.41 m inlet") {
  const double mean = 1.0, height = 0.41; // FSI2 / CFD2: Ū = 1 m/s
  const FluidSceneSettings settings = test::readSettings(
      "  density: 1000\n  viscosity: 1\n"
      "  boundaries:\n"
      "    inlet: {type: velocity-inlet, profile: parabolic, peak: 1.5, "
      "time: {type: ramp, duration: 2}}\n"
      "    top: {type: wall}\n    bottom: {type: wall}\n    outlet: {type: traction-free}\n");
  const BoundaryCondition& inlet = settings.flow.boundaries.front();
  REQUIRE(inlet.group == "inlet");
  CHECK(inlet.peakVelocity == 1.5 * mean);
  auto benchmark = [](double t) { return t < 2.0 ? 0.5 * (1 - std::cos(M_PI * t / 2)) : 1.0; };
  for (double t : {0.0, 0.25, 0.5, 1.0, 1.5, 1.9, 2.0, 2.5, 10.0})
    CHECK(inlet.time(t) == Approx(benchmark(t)).margin(1e-15));
  CHECK(inlet.time(0.5) == Approx(0.14644660940672624).epsilon(1e-15)); // (1 − √2/2)/2

  NavierStokesSolver solver(test::channel2d(2.5, height, 0.05), settings.flow);
  const auto& nodes = solver.space().groupNodes("inlet");
  auto checkInlet = [&](double t) {
    INFO("t = " << t);
    const Eigen::Matrix3Xd x = solver.space().nodePositions(solver.state().vertices);
    REQUIRE(solver.state().time == Approx(t).epsilon(1e-14));
    for (int node : nodes) {
      const double y = x(1, node);
      const double exact = 1.5 * mean * 4 * y * (height - y) / (height * height) * benchmark(t);
      CHECK(solver.state().velocity(0, node) == Approx(exact).margin(1e-14));
      CHECK(solver.state().velocity(1, node) == Approx(0.0).margin(1e-14));
    }
    // Inflow: the outward normal points against the flow.
    CHECK(-solver.flowRate("inlet") == Approx(mean * height * benchmark(t)).epsilon(1e-12));
  };
  solver.step(0.25);
  solver.step(0.25);
  checkInlet(0.5);
  solver.step(2.0);
  checkInlet(2.5);
}
