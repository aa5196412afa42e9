// configs/vessel-pressure-wave.yaml, the 3D elastic vessel, as shipped (mesh, Δt, 3 ms pulse, to
// t = 10 ms) without field output: every window converges within the issue's 7.5 iterations per
// window (6.8 measured), the scene's quantities come out in order along the tube, and the front
// (half-peak arrival of the radial wall displacement) travels within 15 % of the thick-wall
// Moens–Korteweg speed. The benchmark's short pulse is dispersive and its front slower than the
// long-wave speed (measured -6.6 %; validation/vessel.py says why and measures the long wave
// within 3.3 %). Named "fsi: ..." so .ci/run leaves it out of the sanitizer pass.
#include "tests/integration/support/VesselRuns.hpp"

#include <cmath>
#include <fstream>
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

// The lumen mesh as shipped (meshes/fluid/vessel-lumen.geo) in a rigid tube: a pressure drop p0
// over the length L, applied at t = 0, accelerates the core as in an inviscid fluid, u = p0 t /
// (ρ L), while the Stokes layer is thinner than the first wall ring (sqrt(ν t) = 0.05 mm at 1 ms).
// On uniform tetrahedra the no-slip wall held back the cells touching it, half of the lumen, and
// the core ran 4-18 % off (the vessel's wave 5-6 % slow); the graded rings leave 2.4 % there.
TEST_CASE("navier-stokes on the vessel lumen: a pressure drop accelerates the core of a rigid tube "
          "as inviscid flow",
          "[integration][fluid]") {
  const std::string out = freshDir("vessel-lumen-rigid");
  const double p0 = 1333.2, length = 0.05, density = 1000, end = 1e-3; // length: the .geo's L
  std::ofstream(out + "/scene.yaml") << R"(scene: rigid-lumen
time: {window: 1.0e-4, end: )" << end << R"(}
participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Wall
    settings:
      mesh: )" << source("meshes/fluid/vessel-lumen.geo") << R"(
      density: )" << density << R"(
      viscosity: 0.003
      time-step: 1.0e-4
      element: p1p1
      boundaries:
        inlet: {type: pressure-inlet, pressure: {type: table, times: [0, 1], values: [)" << p0 << ", " << p0 << R"(]}}
        outlet: {type: traction-free}
        wall: {type: wall}
      output:
        dir: )" << out << R"(
        every: 0
        watch: {z10: [0, 0, 0.01], z20: [0, 0, 0.02], z30: [0, 0, 0.03], z40: [0, 0, 0.04]}
)";
  const auto run = runToEnd(bin("systole-fluid"), {"--standalone", out + "/scene.yaml"}, {}, 120);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  for (const double z : {0.01, 0.02, 0.03, 0.04}) { // on layers of the mesh: the watch is a vertex
    const auto watch = readCsv(out + "/watch-z" + std::to_string(std::lround(z * 1000)) + ".csv");
    const double t = watch.at("time").back(), uz = watch.at("uz").back(), p = watch.at("p").back();
    INFO("z = " << z << ": uz " << uz << " m/s, p " << p << " Pa at t = " << t);
    CHECK(t == Approx(end));
    CHECK(uz == Approx(p0 * t / (density * length)).epsilon(0.01));
    CHECK(p == Approx(p0 * (1 - z / length)).epsilon(0.01));
  }
}
