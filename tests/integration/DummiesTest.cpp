// The C++ and the C solver dummies coupled through the launcher and the real coupler.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Transport.hpp"

using namespace systole::test;

TEST_CASE("solver dummies C++ <-> C couple implicitly through `systole run`",
          "[integration][transport]") {
  const std::string out = freshDir("dummies" + transportSuffix());
  auto run = runToEnd(bin("systole"), {"run", sceneFor(source("configs/solverdummies.yaml"), out)},
                      {{"SYSTOLE_OUTPUT_DIR", out}}, 60);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  // Each dummy exits 3 if a window's coupled values miss the closed-form fixed point.
  CHECK_THAT(run.out + run.err, Catch::Contains("every window matched the fixed point"));

  const CsvTable iterations = readCsvRows(out + "/iterations.csv");
  CHECK(iterations.header == std::vector<std::string>{"window", "time", "iterations", "converged",
                                                      "Displacement_relative", "Pressure_relative",
                                                      "wall_s"});
  for (const auto& row : iterations.rows) CHECK(row.at(3) == 1.0); // converged
  CHECK(iterations.rows.size() == 10);
}
