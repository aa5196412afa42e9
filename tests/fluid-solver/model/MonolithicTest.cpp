// (c) The monolithic reference: a long run stays finite and bounded, and a pressure step travels
// at the characteristic speed v + c with the Moens–Korteweg c = sqrt(E / (2 ρ r0)), carrying the
// Joukowsky jump ρ c Δv.
#include "fluid-solver/model/MonolithicTube1d.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace systole::fluid;

TEST_CASE("monolithic run of 100 steps of dt = 0.01 stays finite", "[monolithic]") {
  const Tube1dSettings settings;
  const auto snapshots = runMonolithic(settings, 0.01, 100);
  REQUIRE(snapshots.size() == 100);
  CHECK(snapshots.back().time == Approx(1.0));
  const systole::tube::TubeLaw law(settings.wall);
  // Linear acoustics bound the pressure by the Joukowsky value ρ c |Δv| of the largest inlet
  // excursion, 94 · 3 = 282 Pa; allow for reflections off the inlet and nonlinearity.
  const double bound =
      2.0 * settings.density * law.waveSpeed(0.0, settings.density) * settings.inlet.amplitude;
  for (const auto& s : snapshots) {
    REQUIRE(s.pressure.size() == 101);
    CHECK(s.newtonIterations <= 6);
    for (std::size_t i = 0; i < s.pressure.size(); ++i) {
      REQUIRE(std::isfinite(s.velocity[i]));
      REQUIRE(std::abs(s.pressure[i]) < bound);
      REQUIRE(s.area[i] == Approx(law.area(s.pressure[i])).epsilon(1e-14));
    }
  }
}

TEST_CASE("a pressure step travels at v + c (Moens-Korteweg)", "[monolithic][wave]") {
  // Start at rest with v = 10 everywhere, then hold the inlet at 10.1: a small step, so the
  // wave is linear. The first disturbance of a discrete front is smeared, so its arrival at
  // x = 5 is taken where the pressure there crosses half of its final jump.
  Tube1dSettings settings;
  settings.inlet.amplitude = 0.0;
  FlowState initial = restState(settings);
  settings.inlet.mean = 10.1;
  MonolithicTube1d tube(settings, initial);
  const int probe = 50; // x = 5
  const double dt = 1e-3;
  std::vector<double> times{0.0}, pressures{0.0};
  for (int k = 0; k < 100; ++k) {
    tube.step(dt);
    times.push_back(tube.state().time);
    pressures.push_back(tube.state().pressure[probe]);
  }
  const systole::tube::TubeLaw law(settings.wall);
  const double c = law.waveSpeed(0.0, settings.density);
  REQUIRE(c == Approx(std::sqrt(1e4 / (2.0 * 1.0 * std::sqrt(1.0 / std::numbers::pi)))));

  // Joukowsky: behind the front p = ρ c Δv = 9.414 Pa.
  const double jump = pressures.back();
  CHECK(jump == Approx(settings.density * c * 0.1).epsilon(0.01));

  double arrival = -1.0;
  for (std::size_t k = 1; k < pressures.size() && arrival < 0.0; ++k) {
    if (pressures[k] >= 0.5 * jump) {
      const double s = (0.5 * jump - pressures[k - 1]) / (pressures[k] - pressures[k - 1]);
      arrival = times[k - 1] + s * (times[k] - times[k - 1]);
    }
  }
  REQUIRE(arrival > 0.0);
  const double speed = 5.0 / arrival;
  // Tolerance 2%: backward Euler delays the half-height of a front by about dt/3 (0.7% here) and
  // the grid adds dispersion of similar size; measured 104.66 m/s vs 104.14 (0.5%), and within 0.6%
  // for dt from 2e-4 to 1e-3. The bare c = 94.1 is 10% away, so the test does see the convection.
  const double v0 = initial.velocity[probe]; // the flow the front runs into
  CHECK(speed == Approx(v0 + c).epsilon(0.02));
  CHECK(std::abs(speed - c) > 0.05 * c);
}
