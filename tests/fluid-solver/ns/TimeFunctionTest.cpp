// Boundary time functions: the smooth ramp's end points and midpoint, the sine's phase, and the
// tabulated waveform's linear interpolation and periodic wrap (exact values: all are closed-form).
#include "fluid-solver/ns/TimeFunction.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::fluid::ns;

TEST_CASE("Time functions: ramp, sine and periodic table") {
  TimeFunction ramp;
  ramp.kind = TimeFunction::Kind::Ramp;
  ramp.value = 2.0;
  ramp.duration = 0.4;
  CHECK(ramp(0.0) == Approx(0.0).margin(1e-15));
  CHECK(ramp(0.2) == Approx(1.0)); // (1 − cos(π/2))/2 · 2
  CHECK(ramp(0.4) == Approx(2.0));
  CHECK(ramp(7.0) == Approx(2.0));

  TimeFunction sine;
  sine.kind = TimeFunction::Kind::Sine;
  sine.value = 1.0;
  sine.amplitude = 0.5;
  sine.period = 0.8;
  sine.phase = M_PI / 2;
  CHECK(sine(0.0) == Approx(1.5));
  CHECK(sine(0.4) == Approx(0.5));

  TimeFunction table;
  table.kind = TimeFunction::Kind::Table;
  table.times = {0.0, 0.1, 0.3, 0.8};
  table.values = {0.0, 1.0, 0.5, 0.0};
  CHECK(table(0.05) == Approx(0.5));
  CHECK(table(0.2) == Approx(0.75));
  CHECK(table(1.0) == Approx(0.0)); // held after the end when not periodic
  table.periodic = true;
  CHECK(table(0.85) == Approx(0.5)); // 0.85 wraps to 0.05
  CHECK(table(1.8) == Approx(0.75)); // two periods after 0.2
}
