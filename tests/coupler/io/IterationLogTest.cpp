// iterations.csv: header from the first report's measures, one flushed row per window; a path
// that cannot be written is an error naming it.
#include "coupler/io/IterationLog.hpp"
#include "common/Error.hpp"
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace systole;

namespace {
scheme::WindowReport report(long window, double time, long iterations, bool converged,
                            std::vector<double> residuals, double wall) {
  scheme::WindowReport r;
  r.window = window;
  r.time = time;
  r.iterations = iterations;
  r.converged = converged;
  r.measureNames = {"relative(Displacement)", "absolute(Pressure)"};
  r.residuals = std::move(residuals);
  r.wallSeconds = wall;
  return r;
}
} // namespace

TEST_CASE("iterations.csv has one row per window, readable while the run goes on", "[io]") {
  const auto path = (std::filesystem::temp_directory_path() / "systole-iteration-log-test.csv").string();
  io::IterationLog log(path);
  log.write(report(0, 0.1, 3, true, {2.5e-7, 1e-9}, 0.25));
  // Flushed per window: a run that dies keeps what it finished.
  CHECK(test::readText(path) == "window,time,iterations,converged,relative(Displacement),"
                                "absolute(Pressure),wall_s\n1,0.1,3,1,2.5e-07,1e-09,0.25\n");
  log.write(report(1, 0.2, 20, false, {0.125, 3.0}, 1.5));
  const test::CsvTable table = test::readCsvRows(path);
  CHECK(table.header.size() == 7);
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[1] == std::vector<double>{2, 0.2, 20, 0, 0.125, 3.0, 1.5});
  std::filesystem::remove(path);
}

TEST_CASE("an explicit scheme's iterations.csv has no residual columns", "[io]") {
  const auto path = (std::filesystem::temp_directory_path() / "systole-iteration-log-explicit.csv").string();
  {
    io::IterationLog log(path);
    scheme::WindowReport r;
    r.window = 4;
    r.time = 0.5;
    r.iterations = 1;
    r.converged = true;
    r.wallSeconds = 0.001;
    log.write(r);
  }
  CHECK(test::readText(path) == "window,time,iterations,converged,wall_s\n5,0.5,1,1,0.001\n");
  std::filesystem::remove(path);
}

TEST_CASE("iterations.csv refuses a path it cannot write, naming it", "[io]") {
  const std::string path = "/nonexistent-systole-dir/iterations.csv";
  CHECK_THROWS_AS(io::IterationLog(path), Error);
  CHECK_THROWS_WITH(io::IterationLog(path), Catch::StartsWith("cannot write " + path));
}
