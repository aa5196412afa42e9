// One coupled run of the solver dummies (DummyCpp sleeping 20 ms per iteration): timing.csv and the
// printed split, then the scene's quantities after the run and again with `systole quantities`.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Processes.hpp"

#include <cmath>
#include <numeric>
#include <regex>

using namespace systole::test;

namespace {
// The dummies' coupled fixed point at x = 0 (adapters/examples/solverdummy.cpp).
double pressure(double t) { return (t / 12 + std::sin(t)) / 0.875; }
} // namespace

TEST_CASE("a run's timing.csv, time split and quantities", "[integration][quantities][timing]") {
  const std::string out = freshDir("quantities-timing");
  const std::string scene = source("tests/integration/scenes/dummies-timed.yaml");
  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  INFO(run.out << run.err);
  REQUIRE(run.status.success()); // a quantity outside its tolerance does not fail the run

  // --- timing.csv: DummyCpp's solve is its 20 ms sleep per iteration.
  const auto timing = readCsv(out + "/timing.csv");
  const auto iterations = readCsv(out + "/iterations.csv");
  REQUIRE(timing.at("window").size() == 5);
  const auto& its = timing.at("iterations");
  CHECK(its == iterations.at("iterations"));
  CHECK(timing.at("wall_s") == iterations.at("wall_s"));
  const double total = std::accumulate(its.begin(), its.end(), 0.0);
  double solveCpp = 0;
  for (std::size_t w = 0; w < 5; ++w) {
    INFO("window " << w + 1);
    const double cpp = timing.at("solve_DummyCpp_s")[w], c = timing.at("solve_DummyC_s")[w];
    CHECK(cpp >= 0.020 * its[w]); // a sleep never ends early
    CHECK(c < 0.002 * its[w]);    // DummyC computes 10 values
    solveCpp += cpp;
    // Serial: the columns add up to the wall time (each written to 6 digits).
    const double sum = cpp + c + timing.at("mapping_s")[w] + timing.at("acceleration_s")[w] +
                       timing.at("convergence_s")[w] + timing.at("waiting_s")[w];
    CHECK(sum == Approx(timing.at("wall_s")[w]).epsilon(1e-5));
    CHECK(timing.at("waiting_s")[w] >= 0);
    CHECK(timing.at("mapping_s")[w] > 0);
    CHECK(timing.at("convergence_s")[w] > 0);
  }
  // Within 25 % over the run: oversleeping on a loaded machine is all that adds to it.
  CHECK(solveCpp <= 1.25 * 0.020 * total);

  // --- the printed split: DummyCpp's solve dominates.
  std::smatch share;
  REQUIRE(std::regex_search(run.out, share,
                            std::regex("  time split    over 5 windows, [0-9.e+-]+ s: DummyCpp solve ([0-9]+) %, "
                                       "DummyC solve [0-9]+ %, mapping [0-9]+ %, acceleration [0-9]+ %, "
                                       "convergence [0-9]+ %, waiting/transfer [0-9]+ %\n")));
  CHECK(std::stoi(share[1]) >= 80);
  CHECK_THAT(run.out, Catch::Contains("                  DummyCpp solve  "));

  // --- quantities, printed after the summary and written to quantities.csv.
  const auto summary = run.out.find("scene dummies-timed: finished");
  const auto table = run.out.find("  quantities    2 of 3 pass (" + out + "/quantities.csv)\n");
  CHECK(summary != std::string::npos);
  REQUIRE(table != std::string::npos);
  CHECK(summary < table);
  const CsvTable rows = readCsvRows(out + "/quantities.csv");
  CHECK(rows.header ==
        std::vector<std::string>{"name", "value", "reference", "relative_error", "tolerance", "pass", "note"});
  REQUIRE(rows.rows.size() == 4);
  CHECK(rows.rows[0][1] == Approx(pressure(0.5) / 2 + 0.5).epsilon(1e-8));
  CHECK(rows.rows[0][5] == 1);
  // Linear between the windows ending at 0.4 and 0.5.
  const double crossing = 0.4 + (0.5 - pressure(0.4)) / (pressure(0.5) - pressure(0.4)) * 0.1;
  CHECK(rows.rows[1][1] == Approx(crossing).epsilon(1e-8));
  CHECK(rows.rows[2][1] == Approx(pressure(0.5) * 1e-6).epsilon(1e-8));
  CHECK(rows.rows[2][5] == 1);
  CHECK(rows.rows[3][3] == Approx(0.1 / 1.1).epsilon(1e-6));
  CHECK(rows.rows[3][5] == 0);

  // --- recomputed from the output directory: one fails, so exit 3.
  const auto again = runToEnd(bin("systole"), {"quantities", scene, "--output", out}, {}, 20);
  CHECK(again.status.describe() == "exited with code 3");
  CHECK_THAT(again.out, Catch::Contains("    p-max-off ") && Catch::Contains("FAIL"));
  const auto bad = runToEnd(bin("systole"), {"quantities", source("tests/integration/scenes/malformed.yaml")}, {}, 20);
  CHECK(bad.status.describe() == "exited with code 2");
}
