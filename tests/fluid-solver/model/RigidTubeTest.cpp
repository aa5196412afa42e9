// (b) A rigid tube (the partitioned fluid given a = a0 everywhere, at all times): incompressible
// flow in a straight pipe, whose exact solution is v(x, t) = v_in(t) and a linear pressure with
// slope -ρ dv_in/dt. The discretization reproduces it exactly (to solver tolerance), so steady
// inflow stays uniform, and an unsteady inflow leaves the tube as fast as it enters.
#include "fluid-solver/model/Tube1d.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace systole::fluid;

TEST_CASE("rigid tube with constant inflow stays uniform", "[rigid]") {
  Tube1dSettings settings;
  settings.inlet.amplitude = 0.0;
  Tube1d fluid(settings);
  const std::vector<double> rigid(fluid.vertexCount(), settings.wall.area);
  for (int k = 0; k < 5; ++k) fluid.step(0.01, rigid);
  const FlowState& s = fluid.state();
  CHECK((s.velocity.array() - settings.inlet.mean).abs().maxCoeff() < 1e-10);
  // The outlet holds the rest state's invariant, so the pressure stays at p0.
  CHECK((s.pressure.array() - settings.wall.pressure).abs().maxCoeff() < 1e-8);
}

TEST_CASE("rigid tube with unsteady inflow conserves mass", "[rigid]") {
  Tube1dSettings settings; // v_in = 10 + 3 sin(2πt / 0.2)
  Tube1d fluid(settings);
  const std::vector<double> rigid(fluid.vertexCount(), settings.wall.area);
  const double dt = 0.01, dx = fluid.equations().spacing(), rho = settings.density;
  const int n = static_cast<int>(settings.cells);
  double worstMass = 0.0, worstUniformity = 0.0, worstSlope = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double before = fluid.state().velocity[0];
    fluid.step(dt, rigid);
    const FlowState& s = fluid.state();
    // Inflow a_0 v_0 equals outflow a_N v_N: the tube stores no mass.
    const double inflow = s.area[0] * s.velocity[0];
    const double outflow = s.area[n] * s.velocity[n];
    worstMass = std::max(worstMass, std::abs(outflow - inflow) / inflow);
    worstUniformity =
        std::max(worstUniformity, (s.velocity.array() - s.velocity[0]).abs().maxCoeff());
    // Pressure slope from the discrete acceleration of the whole column, at every cell.
    const double slope = -rho * (s.velocity[0] - before) / dt;
    for (int i = 0; i < n; ++i) {
      worstSlope = std::max(worstSlope, std::abs((s.pressure[i + 1] - s.pressure[i]) / dx - slope));
    }
  }
  CHECK(worstMass < 1e-12);
  CHECK(worstUniformity < 1e-9);
  CHECK(worstSlope < 1e-7); // slopes reach ρ · 2π · 3 / 0.2 ≈ 94 Pa/m
}
