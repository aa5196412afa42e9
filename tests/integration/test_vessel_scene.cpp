// configs/vessel-pressure-wave.yaml, the 3D elastic vessel, as shipped (mesh, Δt, 3 ms pulse, to
// t = 10 ms) without field output: every window converges within the 7.5 iterations per
// window (6.1 measured), the scene's quantities come out in order along the tube, and the front
// (half-peak arrival of the radial wall displacement) travels within 15 % of the thick-wall
// Moens–Korteweg speed. The benchmark's short pulse is dispersive and its front slower than the
// long-wave speed (measured -12 %; validation/vessel.py says why and measures the long wave
// within 5 %). Named "fsi: ..." so .ci/run leaves it out of the sanitizer pass.
#include "support/VesselRuns.hpp"

#include <iostream>
#include <numeric>

using namespace systole::test;

TEST_CASE("fsi: vessel-pressure-wave as shipped: converges in <= 7.5 iterations per window, front "
          "within 15 % of Moens-Korteweg",
          "[integration][fsi]") {
  const std::string out = freshDir("fsi-vessel-pressure-wave");
  const std::string scene = vesselVariant(out, withoutFieldOutput({}), false);
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 400);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());

  const auto log = readCsv(out + "/iterations.csv");
  REQUIRE(log.at("converged").size() == 100);
  for (double converged : log.at("converged")) CHECK(converged == 1);
  const auto& its = log.at("iterations");
  const double mean = std::accumulate(its.begin(), its.end(), 0.0) / static_cast<double>(its.size());
  CHECK(mean <= 7.5);

  // The scene's own quantities: peaks and arrivals at the five stations, later downstream.
  const auto quantities = readCsvRows(out + "/quantities.csv");
  REQUIRE(quantities.rows.size() == 15);
  double lastArrival = 0;
  for (std::size_t s = 0; s < 5; ++s) {
    const double peak = quantities.rows[3 * s][1], arrival = quantities.rows[3 * s + 2][1]; // name,value,...
    INFO("station " << vesselStations()[s].first << ": peak " << peak << " mm, arrival " << arrival << " s");
    CHECK(peak > 0.06); // the arrival threshold was crossed
    CHECK(arrival > lastArrival);
    lastArrival = arrival;
  }

  const WaveFront front = measureFront(out);
  REQUIRE(front.arrivals.size() >= 3); // peaks passed z = 10 ... 32.5 mm by 10 ms
  const double expected = thickWallSpeed(3e5);
  std::cout << "vessel: " << mean << " iterations per window; front " << front.speed << " m/s over "
            << front.arrivals.size() << " stations, thick-wall Moens-Korteweg " << expected << " m/s\n";
  CHECK(std::abs(front.speed - expected) <= 0.15 * expected);
}
