// A scene's quantities evaluated on an output directory: from/scale applied, references judged,
// failures reported as values-less rows, quantities.csv and the table exact.
#include "tests/launcher/TestSupport.hpp"
#include "tests/launcher/quantities/Signals.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "quantities/QuantitiesCsv.hpp"
#include "quantities/QuantityEvaluation.hpp"
#include "quantities/QuantityTable.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace systole;
using namespace systole::quantities;
using namespace systole::quantities::test;
using launcher::test::TempDir;

namespace {

std::vector<config::QuantitySettings> quantitiesOf(const std::string& list) {
  const std::string text = "scene: q\n"
                           "time: {window: 0.1, end: 1.0}\n"
                           "participants:\n"
                           "  A: {solver: a, mesh: MA}\n"
                           "  B: {solver: b, mesh: MB}\n"
                           "coupling:\n"
                           "  scheme: serial-explicit\n"
                           "  order: [A, B]\n"
                           "  exchange: [{data: Pressure, from: A, to: B}]\n"
                           "output:\n"
                           "  watch: [{name: tip, mesh: MB, point: [0, 0, 0]}]\n"
                           "  quantities:\n" +
                           list;
  return config::loadSceneFromString(text, "q.yaml").output.quantities;
}

// A start-up transient about another mean (0.02 +- 0.003 for t < 2) before the periodic state
// 0.01 + 0.002 sin(2 pi 1.5 t + 0.3).
double displacement(double t) {
  return t < 2 ? 0.02 + 0.003 * std::sin(2 * M_PI * 1.5 * t) : 0.01 + 0.002 * std::sin(2 * M_PI * 1.5 * t + 0.3);
}

} // namespace

TEST_CASE("from: skips the start-up, scale: converts units", "[quantities][QuantityEvaluation]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("solid"));
  writeCsv(dir.file("solid/tip.csv"), sampled(displacement, 0.005, 6.0), "uy");
  const auto results =
      evaluateAll(quantitiesOf("    - {name: amp-all, file: solid/tip.csv, column: uy, reduce: amplitude}\n"
                               "    - {name: amp, file: solid/tip.csv, column: uy, reduce: amplitude,"
                               " from: 2, scale: 1000}\n"
                               "    - {name: mean, file: solid/tip.csv, column: uy, reduce: mean,"
                               " from: 2, scale: 1000}\n"
                               "    - {name: freq, file: solid/tip.csv, column: uy, reduce: frequency,"
                               " from: 2, periods: 4}\n"
                               "    - {name: up, file: solid/tip.csv, column: uy, reduce: crossing,"
                               " from: 2, scale: 1000, threshold: 11.5, direction: up}\n"),
                  dir.path().string());
  REQUIRE(results.size() == 5);
  for (const auto& r : results) UNSCOPED_INFO(r.name << ": " << r.note);
  // Over the whole series the mid-value (0.0155) lies above everything after the start-up: no
  // period is found there.
  CHECK_FALSE(results[0].value);
  CHECK_THAT(results[0].note,
             Catch::Contains("upward crossings of the mid-value 0.0155") && Catch::Contains("found 0 in t = 0 .. 6"));
  REQUIRE(results[1].value);
  CHECK(*results[1].value == Approx(2.0).epsilon(1e-4)); // mm
  REQUIRE(results[2].value);
  CHECK(*results[2].value == Approx(10.0).epsilon(1e-6));
  REQUIRE(results[3].value);
  CHECK(*results[3].value == Approx(1.5).epsilon(1e-5)); // Hz
  REQUIRE(results[4].value);
  // First t >= 2 with 10 + 2 sin(3 pi t + 0.3) = 11.5 going up: 3 pi t + 0.3 = asin(0.75) + 2 pi k.
  const double expected = (std::asin(0.75) - 0.3 + 2 * M_PI * 3) / (3 * M_PI);
  CHECK(expected >= 2.0);
  CHECK(*results[4].value == Approx(expected).margin(1e-4)); // s: linear interpolation, dt = 5 ms
}

TEST_CASE("references are judged by the relative error", "[quantities][QuantityEvaluation]") {
  TempDir dir;
  writeCsv(dir.file("watch-tip.csv"), sampled([](double t) { return 2 * t; }, 0.1, 1.0), "Displacement_y");
  const auto results = evaluateAll(
      quantitiesOf("    - {name: end, file: watch-tip.csv, column: Displacement_y, reduce: final, reference: 2.02, "
                   "tolerance: 0.01}\n"
                   "    - {name: peak, file: watch-tip.csv, column: Displacement_y, reduce: max, reference: 1.9, "
                   "tolerance: 0.05}\n"
                   "    - {name: low, file: watch-tip.csv, column: Displacement_y, reduce: min, reference: -1}\n"
                   "    - {name: plain, file: watch-tip.csv, column: Displacement_y, reduce: final}\n"),
      dir.path().string());
  REQUIRE(results.size() == 4);
  CHECK(*results[0].relativeError == Approx(0.02 / 2.02));
  CHECK(results[0].pass == true);
  CHECK(*results[1].relativeError == Approx(0.1 / 1.9));
  CHECK(results[1].pass == false);
  CHECK(*results[2].relativeError == Approx(1.0));
  CHECK_FALSE(results[2].pass.has_value()); // a reference without a tolerance judges nothing
  CHECK_FALSE(results[3].relativeError.has_value());
  CHECK_FALSE(results[3].pass.has_value());
  CHECK_FALSE(allPassed(results));
  CHECK(allPassed({results[0], results[2], results[3]}));
}

TEST_CASE("a quantity that cannot be computed fails with a note, and the others still count",
          "[quantities][QuantityEvaluation]") {
  TempDir dir;
  const std::string out = dir.path().string();
  writeCsv(dir.file("watch-tip.csv"), sampled([](double t) { return 2 * t; }, 0.1, 1.0), "Displacement_y");
  const auto results = evaluateAll(
      quantitiesOf(
          "    - {name: drag, file: fluid/forces-obstacle.csv, column: fx, reduce: mean}\n"
          "    - {name: typo, file: watch-tip.csv, column: Displacement_z, reduce: final}\n"
          "    - {name: period, file: watch-tip.csv, column: Displacement_y, reduce: frequency}\n"
          "    - {name: never, file: watch-tip.csv, column: Displacement_y, reduce: crossing, threshold: 5}\n"
          "    - {name: late, file: watch-tip.csv, column: Displacement_y, reduce: max, from: 3}\n"
          "    - {name: ok, file: watch-tip.csv, column: Displacement_y, reduce: final, reference: 2, tolerance: 0}\n"),
      out);
  REQUIRE(results.size() == 6);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK_FALSE(results[i].value.has_value());
    CHECK(results[i].pass == false);
  }
  CHECK(results[0].note == "cannot read " + out +
                               "/fluid/forces-obstacle.csv: No such file or directory (there is no "
                               "directory " +
                               out + "/fluid)");
  CHECK(results[1].note == out + "/watch-tip.csv has no column 'Displacement_z' (it has: time, Displacement_y); "
                                 "did you mean 'Displacement_y'?");
  CHECK(results[2].note == out + "/watch-tip.csv, column 'Displacement_y': needs 2 upward crossings of the "
                                 "mid-value 1 for 1 period, found 1 in t = 0 .. 1; run longer or lower from:");
  CHECK(results[3].note ==
        out + "/watch-tip.csv, column 'Displacement_y': never crosses 5 in t = 0 .. 1 (values 0 .. 2)");
  CHECK(results[4].note == out + "/watch-tip.csv has no rows with time >= 3 (from:); it ends at time 1");
  CHECK(results[5].pass == true);
  CHECK(results[5].note.empty());
}

TEST_CASE("quantities.csv: one row per quantity, empty fields where nothing applies", "[quantities][QuantitiesCsv]") {
  QuantityResult judged{"uy-amp", 0.0808, 0.081, 0.0808 / 0.081 - 1, 0.01, true, ""};
  judged.relativeError = std::abs(*judged.relativeError);
  const QuantityResult failed{"drag",
                              std::nullopt,
                              215.06,
                              std::nullopt,
                              0.01,
                              false,
                              "out/fluid/forces.csv has no column 'fx2' (it has: time, fx); did you mean \"fx\"?"};
  const QuantityResult plain{"f", 1.932, std::nullopt, std::nullopt, std::nullopt, std::nullopt, ""};
  const QuantityResult outside{"lift", 150.0, 149.0, 1.0 / 149.0, 0.005, false, ""};
  CHECK(
      quantitiesCsv({judged, failed, plain, outside}) ==
      "name,value,reference,relative_error,tolerance,pass,note\n"
      "uy-amp,0.0808,0.081,0.002469135802,0.01,1,\n"
      "drag,,215.06,,0.01,0,\"out/fluid/forces.csv has no column 'fx2' (it has: time, fx); did you mean \"\"fx\"\"?\"\n"
      "f,1.932,,,,,\n"
      "lift,150,149,0.006711409396,0.005,0,\n");

  CHECK(quantityTable({judged, failed, plain}, "out/quantities.csv") ==
        "  quantities    1 of 2 pass (out/quantities.csv)\n"
        "    name    value   reference  error    tolerance  result\n"
        "    uy-amp  0.0808  0.081      0.247 %  1 %        pass\n"
        "    drag    -       215.06     -        1 %        FAIL: out/fluid/forces.csv has no column 'fx2' (it has: "
        "time, fx); did you mean \"fx\"?\n"
        "    f       1.932   -          -        -          -\n");
}
