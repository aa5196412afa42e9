// output.quantities: what is read, and the exact message for each invalid entry.
#include "coupler/config/SceneLoader.hpp"

#include "tests/coupler/support/SceneErrors.hpp"

#include <catch2/catch.hpp>

using namespace systole::config;

namespace {

// Line numbers below refer to this text: the quantities start at line 13.
const char* const kBase = R"(scene: q
time: {window: 0.1, end: 1.0}
participants:
  A: {solver: a, mesh: MA}
  B: {solver: b, mesh: MB}
coupling:
  scheme: serial-explicit
  order: [A, B]
  exchange: [{data: Displacement, from: A, to: B}]
output:
  watch: [{name: tip, mesh: MA, point: [0, 0, 0]}]
  quantities:
)";

std::string withQuantities(const std::string& list) { return kBase + list; }
std::vector<std::string> errorsOf(const std::string& list) {
  return systole::test::sceneErrors(withQuantities(list), "q.yaml");
}
std::string errorOf(const std::string& list) { return systole::test::onlySceneError(withQuantities(list), "q.yaml"); }

} // namespace

TEST_CASE("quantities are read with their options and defaults", "[scene][quantities]") {
  const Scene s = loadSceneFromString(
      withQuantities("    - {name: uy, file: watch-tip.csv, column: Displacement_y, reduce: final}\n"
                     "    - name: lift-amp\n"
                     "      file: fluid/forces-obstacle.csv\n"
                     "      column: fy\n"
                     "      reduce: amplitude\n"
                     "      from: 4.5\n"
                     "      scale: 1000\n"
                     "      reference: 149.78\n"
                     "      tolerance: 0.02\n"
                     "    - {name: f, file: watch-tip.csv, column: Displacement_y, reduce: frequency, periods: 3}\n"
                     "    - {name: t-up, file: watch-tip.csv, column: Displacement_x, reduce: crossing, threshold: "
                     "-0.5, direction: down}\n"),
      "q.yaml");
  const auto& q = s.output.quantities;
  REQUIRE(q.size() == 4);
  CHECK(q[0].name == "uy");
  CHECK(q[0].file == "watch-tip.csv");
  CHECK(q[0].column == "Displacement_y");
  CHECK(q[0].reduce == Reduction::Final);
  CHECK_FALSE(q[0].from);
  CHECK(q[0].scale == 1.0);
  CHECK_FALSE(q[0].reference);
  CHECK_FALSE(q[0].tolerance);
  CHECK(q[0].line == 13);
  CHECK(q[1].reduce == Reduction::Amplitude);
  CHECK(q[1].from == 4.5);
  CHECK(q[1].scale == 1000.0);
  CHECK(q[1].reference == 149.78);
  CHECK(q[1].tolerance == 0.02);
  CHECK(q[2].reduce == Reduction::Frequency);
  CHECK(q[2].periods == 3);
  CHECK(q[3].reduce == Reduction::Crossing);
  CHECK(q[3].threshold == -0.5);
  CHECK(q[3].direction == CrossingDirection::Down);
}

TEST_CASE("quantities: unknown keys and reductions get the nearest match", "[scene][quantities]") {
  CHECK(errorOf("    - {name: a, file: watch-tip.csv, column: c, reduce: final, tolerence: 0.1}\n") ==
        "q.yaml:13: output.quantities[0].tolerence: unknown key 'tolerence'; did you mean 'tolerance'?");
  CHECK(errorOf("    - {name: a, file: watch-tip.csv, column: c, reduce: amplitud}\n") ==
        "q.yaml:13: output.quantities[0].reduce: 'amplitud' is not one of: final, min, max, mean, amplitude, "
        "frequency, period, time-of-max, time-of-min, crossing; did you mean 'amplitude'?");
  CHECK(errorOf("    - {name: a, file: watch-tip.csv, column: c, reduce: crossing, threshold: 1, direction: dwon}\n") ==
        "q.yaml:13: output.quantities[0].direction: 'dwon' is not one of: up, down, any; did you mean 'down'?");
  CHECK(errorOf("  quantities-x: 1\n") ==
        "q.yaml:13: output.quantities-x: unknown key 'quantities-x'; did you mean 'quantities'?");
}

TEST_CASE("quantities: required keys, names and files", "[scene][quantities]") {
  CHECK(errorsOf("    - {name: a}\n") ==
        std::vector<std::string>{"q.yaml:13: output.quantities[0]: missing required key 'file'",
                                 "q.yaml:13: output.quantities[0]: missing required key 'column'",
                                 "q.yaml:13: output.quantities[0]: missing required key 'reduce'"});
  CHECK(errorsOf("    - {name: a, file: watch-tip.csv, column: c, reduce: max}\n"
                 "    - {name: a, file: watch-tip.csv, column: c, reduce: min}\n"
                 "    - {name: 'x,y', file: /abs/f.csv, column: c, reduce: min}\n"
                 "    - {name: z, file: watch-top.csv, column: c, reduce: min}\n"
                 "    - 3\n") ==
        std::vector<std::string>{
            "q.yaml:14: output.quantities[1].name: quantity 'a' is already defined at line 13",
            "q.yaml:15: output.quantities[2].name: quantity names may use only letters, digits, '_' and '-' (they "
            "are rows of quantities.csv), got 'x,y'",
            "q.yaml:15: output.quantities[2].file: must be relative to the output directory ($SYSTOLE_OUTPUT_DIR, "
            "else output.dir), e.g. watch-tip.csv or fluid/forces-obstacle.csv, got '/abs/f.csv'",
            "q.yaml:16: output.quantities[3].file: the coupler writes watch-top.csv only for a watch point 'top', "
            "and watch point 'top' is not in output.watch (have: tip); did you mean 'tip'?",
            "q.yaml:17: output.quantities[4]: expected a mapping with name, file, column and reduce"});
}

TEST_CASE("quantities: options that do not apply to the reduction, and their ranges", "[scene][quantities]") {
  CHECK(errorsOf("    - {name: a, file: watch-tip.csv, column: c, reduce: mean, periods: 2}\n"
                 "    - {name: b, file: watch-tip.csv, column: c, reduce: frequency, periods: 0}\n"
                 "    - {name: c, file: watch-tip.csv, column: c, reduce: frequency, scale: 1000}\n"
                 "    - {name: d, file: watch-tip.csv, column: c, reduce: max, threshold: 1, direction: up}\n"
                 "    - {name: e, file: watch-tip.csv, column: c, reduce: crossing}\n"
                 "    - {name: f, file: watch-tip.csv, column: c, reduce: final, tolerance: -0.1, reference: 2}\n"
                 "    - {name: g, file: watch-tip.csv, column: c, reduce: final, tolerance: 0.1}\n"
                 "    - {name: h, file: watch-tip.csv, column: c, reduce: final, reference: 0}\n"
                 "    - {name: i, file: watch-tip.csv, column: c, reduce: final, scale: 0, from: soon}\n") ==
        std::vector<std::string>{
            "q.yaml:13: output.quantities[0].periods: applies only to reduce: frequency and period "
            "(this quantity reduces by mean)",
            "q.yaml:14: output.quantities[1].periods: must be >= 1, got 0",
            "q.yaml:15: output.quantities[2].scale: does not apply to reduce: frequency (its result is in Hz "
            "whatever the values' unit)",
            "q.yaml:16: output.quantities[3].threshold: applies only to reduce: crossing "
            "(this quantity reduces by max)",
            "q.yaml:16: output.quantities[3].direction: applies only to reduce: crossing "
            "(this quantity reduces by max)",
            "q.yaml:17: output.quantities[4]: missing required key 'threshold' (reduce: crossing finds the first time "
            "the value crosses it)",
            "q.yaml:18: output.quantities[5].tolerance: must be >= 0, got -0.1",
            "q.yaml:19: output.quantities[6].tolerance: needs a reference: (the tolerance is relative to it)",
            "q.yaml:20: output.quantities[7].reference: must not be 0 (the relative error divides by it)",
            "q.yaml:21: output.quantities[8].from: expected a number, got 'soon'",
            "q.yaml:21: output.quantities[8].scale: must not be 0 (it multiplies every value)"});
  // A misspelled reduction: what applies to it is unknown, so only the reduction is reported.
  CHECK(errorOf("    - {name: a, file: watch-tip.csv, column: c, reduce: frequncy, periods: 2}\n") ==
        "q.yaml:13: output.quantities[0].reduce: 'frequncy' is not one of: final, min, max, mean, amplitude, "
        "frequency, period, time-of-max, time-of-min, crossing; did you mean 'frequency'?");
}

TEST_CASE("quantities: period and the times of the extremes are in s whatever the values' unit",
          "[scene][quantities]") {
  CHECK(errorsOf("    - {name: a, file: watch-tip.csv, column: c, reduce: period, periods: 2}\n"
                 "    - {name: b, file: watch-tip.csv, column: c, reduce: time-of-max, scale: 1000}\n"
                 "    - {name: c, file: watch-tip.csv, column: c, reduce: time-of-min, periods: 2}\n") ==
        std::vector<std::string>{
            "q.yaml:14: output.quantities[1].scale: does not apply to reduce: time-of-max (its result is in s "
            "whatever the values' unit)",
            "q.yaml:15: output.quantities[2].periods: applies only to reduce: frequency and period "
            "(this quantity reduces by time-of-min)"});
}
