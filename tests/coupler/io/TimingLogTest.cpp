// timing.csv and the coupler's summary split, from reports with known numbers.
#include "coupler/io/TimingLog.hpp"
#include "common/Error.hpp"
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace systole;

namespace {

scheme::WindowReport report(long window, long iterations, double wall, std::vector<double> solves,
                            double mapping, double acceleration, double convergence,
                            double waiting) {
  scheme::WindowReport r;
  r.window = window;
  r.iterations = iterations;
  r.wallSeconds = wall;
  r.participants = {"Fluid", "Solid"};
  r.timing.solveSeconds = std::move(solves);
  r.timing.mappingSeconds = mapping;
  r.timing.accelerationSeconds = acceleration;
  r.timing.convergenceSeconds = convergence;
  r.timing.waitingSeconds = waiting;
  return r;
}

} // namespace

TEST_CASE("timing.csv has a row per window and the summary splits the totals", "[io][timing]") {
  const auto path =
      (std::filesystem::temp_directory_path() / "systole-timing-log-test.csv").string();
  {
    io::TimingLog log(path, false);
    log.write(report(0, 3, 1.0, {0.6, 0.3}, 0.02, 0.01, 0.004, 0.064));
    log.write(report(1, 5, 1.5, {0.9, 0.45}, 0.03, 0.015, 0.006, 0.096));
    CHECK(log.windows() == 2);
    CHECK(log.wallSeconds() == 2.5);
    CHECK(log.totals().solveSeconds.at(0) == Approx(1.5));
    CHECK(log.totals().solveSeconds.at(1) == Approx(0.75));
    CHECK(log.split() ==
          "time split over 2 windows (2.5 s): Fluid solve 1.5 s (0.75 s/window, 60 %), "
          "Solid solve 0.75 s (0.375 s/window, 30 %), mapping 0.05 s (0.025 s/window, 2 %), "
          "acceleration 0.025 s (0.0125 s/window, 1 %), convergence 0.01 s (0.005 s/window, 0 %), "
          "waiting/transfer 0.16 s (0.08 s/window, 6 %)");
  }
  CHECK(test::readText(path) ==
        "window,iterations,wall_s,solve_Fluid_s,solve_Solid_s,mapping_s,acceleration_s,"
        "convergence_s,waiting_s\n"
        "1,3,1,0.6,0.3,0.02,0.01,0.004,0.064\n"
        "2,5,1.5,0.9,0.45,0.03,0.015,0.006,0.096\n");
  io::TimingLog parallel(path, true);
  parallel.write(report(0, 2, 1.0, {0.9, 0.8}, 0.0, 0.0, 0.0, 0.1));
  CHECK_THAT(parallel.split(),
             Catch::EndsWith("waiting/transfer 0.1 s (0.1 s/window, 10 %) (parallel scheme: the "
                             "solves overlap, so the shares may add up to more than 100 %)"));
  std::filesystem::remove(path);
}

TEST_CASE("timing.csv refuses a path it cannot write, naming it", "[io][timing]") {
  const std::string path = "/nonexistent-systole-dir/timing.csv";
  CHECK_THROWS_AS(io::TimingLog(path, false), Error);
  CHECK_THROWS_WITH(io::TimingLog(path, false), Catch::StartsWith("cannot write " + path));
}
