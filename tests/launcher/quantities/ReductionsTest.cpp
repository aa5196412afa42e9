// The reductions on synthetic series whose mean, amplitude, frequency and crossings are known.
#include "tests/launcher/quantities/Signals.hpp"
#include "quantities/Periods.hpp"
#include "quantities/Reductions.hpp"

#include <catch2/catch.hpp>

using namespace systole::quantities;
using namespace systole::quantities::test;
using systole::config::CrossingDirection;

namespace {
double valueOf(const Reduced& r) {
  INFO(r.note);
  REQUIRE(r.value.has_value());
  return *r.value;
}
std::string noteOf(const Reduced& r) {
  CHECK_FALSE(r.value.has_value());
  return r.note;
}
} // namespace

TEST_CASE("a sampled sine gives its mean, amplitude and frequency (Turek-Hron, last period)",
          "[quantities][Reductions]") {
  // 2 + 0.5 sin(2 pi 1.7 t + 0.3), 58.8 samples per period over 8.5 periods.
  const Series s = sampled(sine(2.0, 0.5, 1.7), 0.01, 5.0);
  CHECK(valueOf(periodicMean(s)) == Approx(2.0).margin(1e-5));
  CHECK(valueOf(periodicAmplitude(s)) == Approx(0.5).epsilon(1e-5));
  CHECK(valueOf(frequency(s, 1)) == Approx(1.7).epsilon(1e-5));
  CHECK(valueOf(frequency(s, 7)) == Approx(1.7).epsilon(1e-5));
  CHECK(valueOf(finalValue(s)) == Approx(sine(2.0, 0.5, 1.7)(5.0)).epsilon(1e-14));
  // min and max are the samples': within (1 - cos(pi / 58.8)) A of the true extremes, never beyond.
  CHECK(valueOf(maximum(s)) <= 2.5);
  CHECK(valueOf(maximum(s)) >= 2.5 - 0.5 * (1 - std::cos(M_PI * 1.7 * 0.01)));
  CHECK(valueOf(minimum(s)) >= 1.5);
  CHECK(valueOf(minimum(s)) <= 1.5 + 0.5 * (1 - std::cos(M_PI * 1.7 * 0.01)));
}

TEST_CASE("a coarsely sampled sine: the period's extremes are refined by a parabola", "[quantities][Reductions]") {
  // 12 samples per period: the plain sample extremes would miss the amplitude by up to
  // 1 - cos(pi / 12) = 3.4 % (2.5 % at this phase).
  const Series s = sampled(sine(-1.0, 0.02, 1.7, 0.3), 1.0 / (12 * 1.7), 5.0);
  CHECK(valueOf(periodicAmplitude(s)) == Approx(0.02).epsilon(2e-3));
  CHECK(valueOf(periodicMean(s)) == Approx(-1.0).margin(1e-6));
  CHECK(valueOf(frequency(s, 3)) == Approx(1.7).epsilon(1e-9)); // equidistant crossings
}

TEST_CASE("noise near the mid-value does not count as extra periods", "[quantities][Reductions][Periods]") {
  // 3 % noise on a densely sampled sine: without hysteresis the noise crosses the mid-value
  // several times per passage (16 upward crossings here instead of 8).
  const auto f = sine(2.0, 0.5, 1.7);
  const Series clean = sampled(f, 0.001, 5.0);
  const Series s = noisy(clean, 0.03 * 0.5);
  const Periods p = findPeriods(s);
  CHECK(p.crossings.size() == findPeriods(clean).crossings.size());
  CHECK(p.crossings.size() == 8);
  for (std::size_t k = 1; k < p.crossings.size(); ++k)
    CHECK(p.crossings[k] - p.crossings[k - 1] == Approx(1 / 1.7).epsilon(0.01));
  CHECK(valueOf(frequency(s, 3)) == Approx(1.7).epsilon(3e-3));
  CHECK(valueOf(periodicMean(s)) == Approx(2.0).margin(0.01 * 0.5));
  // The noise can only widen the extremes, by at most its level.
  CHECK(valueOf(periodicAmplitude(s)) >= 0.5 * (1 - 1e-3));
  CHECK(valueOf(periodicAmplitude(s)) <= 0.5 * (1 + 0.03 + 1e-3));
}

TEST_CASE("small noise on the benchmark sampling leaves the numbers within the noise", "[quantities][Reductions]") {
  const Series s = noisy(sampled(sine(2.0, 0.5, 1.7), 0.01, 5.0), 0.01 * 0.5);
  CHECK(findPeriods(s).crossings.size() == 8);
  CHECK(valueOf(frequency(s, 3)) == Approx(1.7).epsilon(2e-3));
  CHECK(valueOf(periodicMean(s)) == Approx(2.0).margin(0.01 * 0.5));
  CHECK(valueOf(periodicAmplitude(s)) == Approx(0.5).epsilon(0.011));
}

TEST_CASE("too few periods are said, with what was found", "[quantities][Reductions][Periods]") {
  // 1.25 Hz from t = 0, where it starts at the mid-value going up (that start is no crossing): the
  // upward crossings are at 0.8, 1.6, 2.4 s. Samples hit the extremes, so the mid-value is 2.
  const Series s = sampled(sine(2.0, 0.5, 1.25, 0.0), 0.01, 1.0);
  CHECK(findPeriods(s).crossings.size() == 1);
  CHECK(noteOf(periodicAmplitude(s)) ==
        "needs 2 upward crossings of the mid-value 2 for 1 period, found 1 in t = 0 .. 1; run longer or lower from:");
  CHECK(noteOf(frequency(sampled(sine(2.0, 0.5, 1.25, 0.0), 0.01, 3.0), 3)) ==
        "needs 4 upward crossings of the mid-value 2 for 3 periods, found 3 in t = 0 .. 3; run longer or lower from:");
  CHECK(noteOf(periodicMean(sampled([](double) { return 4.0; }, 0.1, 1.0))) ==
        "the values are constant (4) in t = 0 .. 1: no periods");
  CHECK(noteOf(finalValue(Series{})) == "no samples");
}

TEST_CASE("a ramp crosses its threshold where linear interpolation puts it", "[quantities][Reductions]") {
  const Series ramp = sampled([](double t) { return 2 * t; }, 0.1, 1.0);
  // Between t = 0.2 (0.4) and 0.3 (0.6).
  CHECK(valueOf(firstCrossing(ramp, 0.55, CrossingDirection::Up)) == Approx(0.275).epsilon(1e-12));
  CHECK(valueOf(firstCrossing(ramp, 0.55, CrossingDirection::Any)) == Approx(0.275).epsilon(1e-12));
  CHECK(noteOf(firstCrossing(ramp, 0.55, CrossingDirection::Down)) ==
        "never crosses 0.55 downwards in t = 0 .. 1 (values 0 .. 2)");
  CHECK(noteOf(firstCrossing(ramp, 3.0, CrossingDirection::Any)) == "never crosses 3 in t = 0 .. 1 (values 0 .. 2)");
  // Falling: 2 - 2t crosses 0.55 downwards at 0.725; a sample exactly on the threshold ends the crossing.
  const Series fall = sampled([](double t) { return 2 - 2 * t; }, 0.1, 1.0);
  CHECK(valueOf(firstCrossing(fall, 0.55, CrossingDirection::Down)) == Approx(0.725).epsilon(1e-12));
  CHECK(valueOf(firstCrossing(fall, 1.0, CrossingDirection::Down)) == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("crossing direction any takes whichever comes first", "[quantities][Reductions]") {
  // A triangle: up to 1 at t = 1, down to -1 at t = 3, up again.
  const Series tri = sampled([](double t) { return t <= 1 ? t : t <= 3 ? 2 - t : t - 4; }, 0.25, 5.0);
  CHECK(valueOf(firstCrossing(tri, -0.5, CrossingDirection::Any)) == Approx(2.5));
  CHECK(valueOf(firstCrossing(tri, -0.5, CrossingDirection::Up)) == Approx(3.5));
  CHECK(valueOf(firstCrossing(tri, 0.5, CrossingDirection::Down)) == Approx(1.5));
}

TEST_CASE("tail keeps t >= from, scaled multiplies the values", "[quantities][Series]") {
  const Series s = sampled([](double t) { return t * t; }, 0.5, 2.0); // 0, .5, 1, 1.5, 2
  const Series t = tail(s, 1.0);
  CHECK(t.time == std::vector<double>{1.0, 1.5, 2.0});
  CHECK(t.value == std::vector<double>{1.0, 2.25, 4.0});
  CHECK(tail(s, 2.1).empty());
  CHECK(tail(s, -1.0).size() == 5);
  CHECK(scaled(t, 1000).value == std::vector<double>{1000.0, 2250.0, 4000.0});
}

TEST_CASE("the period is the frequency's inverse; the times of the extremes are refined like them",
          "[quantities][Reductions]") {
  // 2 + 0.5 sin(2 pi 1.7 t + 0.3): maxima at t = (pi/2 - 0.3) / (2 pi 1.7) + k / 1.7, minima half a
  // period later. 20 samples per period: the parabola puts the time within ~0.1 % of a period
  // (the plain sample time is off by up to half a sample, 2.5 %).
  const Series s = sampled(sine(2.0, 0.5, 1.7), 1.0 / (20 * 1.7), 2.0);
  CHECK(valueOf(period(s, 2)) == Approx(1 / 1.7).epsilon(1e-9));
  CHECK(valueOf(period(s, 2)) == Approx(1 / valueOf(frequency(s, 2))).epsilon(1e-14));
  const double firstMax = (M_PI / 2 - 0.3) / (2 * M_PI * 1.7);
  // The largest sample decides which maximum: all are equal but for sampling, so any of them.
  const double tMax = valueOf(timeOfMaximum(s));
  const double cycles = (tMax - firstMax) * 1.7;
  CHECK(std::abs(cycles - std::round(cycles)) < 1e-3);
  const double tMin = valueOf(timeOfMinimum(s));
  const double halfCycles = (tMin - firstMax) * 1.7 - 0.5;
  CHECK(std::abs(halfCycles - std::round(halfCycles)) < 1e-3);
  // A single peak, as the flap's first swing: its time, not a sample's.
  const Series peak = sampled([](double t) { return 0.2 - (t - 0.7531) * (t - 0.7531); }, 0.01, 2.0);
  CHECK(valueOf(timeOfMaximum(peak)) == Approx(0.7531).epsilon(1e-12)); // a parabola is exact
  CHECK(noteOf(timeOfMaximum(Series{})) == "no samples");
  CHECK(noteOf(period(sampled(sine(0, 1, 0.1), 0.1, 2.0), 1)).find("needs 2 upward crossings") != std::string::npos);
}
