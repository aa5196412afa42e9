// The shipped fluid–structure scenes (configs/turek-hron-fsi{1,2,3}.yaml and
// configs/perpendicular-flap.yaml) run through `systole run` as users run them, made small by
// sceneVariant: the coarse fluid mesh, a short time, no field output. What is checked: every
// window converges, the iterations per window, the scene's own quantities within the CI
// tolerance (15 %, where the scene's targets on its default mesh are 1-10 %), and the force
// balance: the force the fluid wrote on the flag (fluid/forces-flag.csv) is the force the solid
// applied (solid/interface-load.csv), window by window, to 1e-10 — the conservative mapping
// keeps totals, and in these serial schemes the acceleration touches only the displacement.
// Named "fsi: ..." so .ci/run can leave them out of the sanitizer pass (the same code runs there
// in the smaller navier-stokes and solid cases).
#include "tests/support/Csv.hpp"
#include "tests/integration/support/SceneVariant.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

using namespace systole::test;

namespace {

const std::string kCoarseFlagMesh = "meshes/fluid/turek-hron-fluid-coarse.geo";

struct Quantity {
  double value = NAN, reference = NAN;
  bool pass = false;
};

/// quantities.csv by name (name,value,reference,relative_error,tolerance,pass,note).
std::map<std::string, Quantity> readQuantities(const std::string& path) {
  const CsvCells table = readCsvCells(path);
  REQUIRE(table.header == std::vector<std::string>{"name", "value", "reference", "relative_error",
                                                   "tolerance", "pass", "note"});
  std::map<std::string, Quantity> result;
  for (const auto& cells : table.rows) {
    REQUIRE(cells.size() >= 6);
    Quantity& q = result[cells[0]];
    q.value = cells[1].empty() ? NAN : std::stod(cells[1]);
    q.reference = cells[2].empty() ? NAN : std::stod(cells[2]);
    q.pass = cells[5] == "1";
  }
  return result;
}

/// Every window converged; returns the mean iterations per window.
double meanIterations(const std::string& out, std::size_t windows) {
  const auto log = readCsv(out + "/iterations.csv");
  const auto& converged = log.at("converged");
  CHECK(converged.size() == windows);
  for (std::size_t w = 0; w < converged.size(); ++w) {
    INFO("window " << w + 1);
    CHECK(converged[w] == 1);
  }
  const auto& its = log.at("iterations");
  return std::accumulate(its.begin(), its.end(), 0.0) / static_cast<double>(its.size());
}

/// The fluid's force on the flag against the load the solid applied, at every window both wrote.
void checkForceBalance(const std::string& out) {
  const auto fluid = readCsv(out + "/fluid/forces-flag.csv");
  const auto solid = readCsv(out + "/solid/interface-load.csv");
  std::map<double, std::size_t> solidRow; // the solid also writes t = 0 (no load yet)
  for (std::size_t i = 0; i < solid.at("time").size(); ++i) solidRow[solid.at("time")[i]] = i;
  const auto& times = fluid.at("time");
  REQUIRE(times.size() > 2);
  double largest = 0, worst = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    INFO("t = " << times[i]);
    const auto row = solidRow.find(times[i]);
    REQUIRE(row != solidRow.end());
    const std::size_t j = row->second;
    const double fx = fluid.at("fx")[i], fy = fluid.at("fy")[i];
    const double size = std::hypot(fx, fy);
    const double gap = std::hypot(fx - solid.at("fx")[j], fy - solid.at("fy")[j]);
    CHECK(gap <= 1e-10 * size);
    largest = std::max(largest, size);
    worst = std::max(worst, gap / size);
  }
  CHECK(largest > 0); // a balance of zeros would prove nothing
  std::cout << "force balance over " << times.size() << " windows: largest |f| " << largest
            << " N/m, worst relative gap " << worst << "\n";
}

std::string summaryOf(const Finished& run) { return run.out.substr(run.out.find("scene ")); }

/// A Turek–Hron scene's first `windows` windows (to `end` s) on the coarse mesh, no field output
/// or quantities: every window converges, at most 7 iterations per window, forces balance.
void runFirstWindows(const std::string& config, const std::string& end, std::size_t windows) {
  const std::string out = freshDir("fsi-" + std::filesystem::path(config).stem().string());
  const std::string scene = sceneVariant(config, out,
                                         withoutFieldOutput({{"participants.Fluid.settings.mesh", source(kCoarseFlagMesh)},
                                                             {"time.end", end},
                                                             {"output.quantities", "[]"}}));
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 400);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  CHECK(meanIterations(out, windows) <= 7.0);
  checkForceBalance(out);
}

} // namespace

TEST_CASE("fsi: turek-hron-fsi1, coarse and short: steady uy, drag, lift within 15 %, forces balance",
          "[integration][fsi]") {
  const std::string out = freshDir("fsi-turek-hron-fsi1");
  // t = 8 s: the ramp ends at 2 s and the flag has settled to ~1 % of its steady deflection.
  const std::string scene = sceneVariant(
      "configs/turek-hron-fsi1.yaml", out,
      withoutFieldOutput({{"participants.Fluid.settings.mesh", source(kCoarseFlagMesh)},
                          {"time.end", "8.0"},
                          {"output.quantities.1.tolerance", "0.15"},
                          {"output.quantities.2.tolerance", "0.15"},
                          {"output.quantities.3.tolerance", "0.15"}}));
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 400);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  const double iterations = meanIterations(out, 80);
  CHECK(iterations <= 5.0); // 3.4 measured
  const auto q = readQuantities(out + "/quantities.csv");
  for (const char* name : {"uy", "drag", "lift"}) {
    INFO(name << " = " << q.at(name).value << " against " << q.at(name).reference);
    CHECK(q.at(name).pass);
  }
  checkForceBalance(out);
}

TEST_CASE("fsi: turek-hron-fsi3, coarse, first windows: the added-mass case converges in few iterations",
          "[integration][fsi]") {
  // The flag as dense as the fluid: plain iteration diverges here; IQN-ILS must converge every
  // window in few iterations from the start (the flow is still slow, the added mass is not).
  runFirstWindows("configs/turek-hron-fsi3.yaml", "0.1", 50);
}

TEST_CASE("fsi: turek-hron-fsi2, coarse, first windows: converges, forces balance", "[integration][fsi]") {
  runFirstWindows("configs/turek-hron-fsi2.yaml", "0.05", 25);
}

TEST_CASE("fsi: perpendicular-flap, first swing: converges in about 2 iterations, peak within 15 %, "
          "no wiggles", "[integration][fsi]") {
  // The scene's own mesh (it is coarse already) to t = 1 s: past the tip's first peak (0.1991 m
  // at 0.75 s in the preCICE + OpenFOAM + deal.II reference).
  const std::string out = freshDir("fsi-perpendicular-flap");
  const std::string scene = sceneVariant("configs/perpendicular-flap.yaml", out,
                                         withoutFieldOutput({{"time.end", "1.0"},
                                                             {"output.quantities.0.tolerance", "0.15"},
                                                             {"output.quantities.1.tolerance", "0.15"}}));
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 400);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  CHECK(meanIterations(out, 100) <= 2.5); // 2.0 measured
  const auto q = readQuantities(out + "/quantities.csv");
  for (const char* name : {"tip-peak", "tip-peak-time"}) {
    INFO(name << " = " << q.at(name).value << " against " << q.at(name).reference);
    CHECK(q.at(name).pass);
  }
  // No wiggles: the tip rises to its one maximum and falls after it, sample by sample. With
  // Newmark the flap's 10 and 22 Hz modes, rung by the sudden start, put three maxima near the
  // peak (0.69, 0.71, 0.73 s) and steps on both flanks.
  const auto tip = readCsv(out + "/watch-tip.csv");
  const auto& ux = tip.at("Displacement_x");
  const auto peak = static_cast<std::size_t>(std::max_element(ux.begin(), ux.end()) - ux.begin());
  std::size_t turns = 0;
  for (std::size_t i = 1; i < ux.size(); ++i)
    if ((i <= peak) != (ux[i] > ux[i - 1])) ++turns;
  CHECK(turns == 0);
  CHECK(peak > 0);
  CHECK(peak + 1 < ux.size());
}

// --- label long: the scenes as shipped, their own tolerances (the targets) -------------------

TEST_CASE("fsi: turek-hron-fsi1 as shipped: uy and drag within 1 %, lift within 3 %", "[.long][fsi]") {
  const std::string out = freshDir("fsi-long-turek-hron-fsi1");
  const std::string scene = sceneVariant("configs/turek-hron-fsi1.yaml", out, {});
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 7000);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  CHECK(meanIterations(out, 200) <= 5.0);
  const auto q = readQuantities(out + "/quantities.csv");
  for (const char* name : {"uy", "drag", "lift"}) {
    INFO(name << " = " << q.at(name).value << " against " << q.at(name).reference);
    CHECK(q.at(name).pass);
  }
  checkForceBalance(out);
}

TEST_CASE("fsi: perpendicular-flap as shipped: peak, its time and the period against preCICE's run, "
          "at most 2 iterations per window", "[.long][fsi]") {
  const std::string out = freshDir("fsi-long-perpendicular-flap");
  const std::string scene = sceneVariant("configs/perpendicular-flap.yaml", out, {});
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 3600);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  CHECK(meanIterations(out, 500) <= 2.0);
  const auto q = readQuantities(out + "/quantities.csv");
  for (const char* name : {"tip-peak", "tip-peak-time", "tip-period"}) {
    INFO(name << " = " << q.at(name).value << " against " << q.at(name).reference);
    CHECK(q.at(name).pass);
  }
}

// FSI2 and FSI3 as shipped: about an hour each on 2 cores. Every window converges, the scene's
// own targets pass (uy amplitude, the frequencies and the drag mean within 5 %, the lift
// amplitude within 10 %) and the forces balance.
static void runPeriodicAsShipped(const std::string& config, std::size_t windows, double iterations) {
  const std::string out = freshDir("fsi-long-" + std::filesystem::path(config).stem().string());
  const std::string scene = sceneVariant(config, out, withoutFieldOutput({}));
  // FSI2 took 7006 s on this 2-core machine shared with other runs.
  const auto run = runToEnd(bin("systole"), {"run", scene}, {}, 10000);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  std::cout << summaryOf(run);
  CHECK(meanIterations(out, windows) <= iterations);
  const auto q = readQuantities(out + "/quantities.csv");
  for (const char* name : {"uy-amplitude", "uy-frequency", "ux-frequency", "drag-mean", "lift-amplitude"}) {
    INFO(name << " = " << q.at(name).value << " against " << q.at(name).reference);
    CHECK(q.at(name).pass);
  }
  checkForceBalance(out);
}

TEST_CASE("fsi: turek-hron-fsi2 as shipped: amplitudes, frequencies, drag within the targets",
          "[.long][fsi]") {
  runPeriodicAsShipped("configs/turek-hron-fsi2.yaml", 7500, 8.0);
}

TEST_CASE("fsi: turek-hron-fsi3 as shipped: amplitudes, frequencies, drag within the targets, "
          "at most 7 iterations per window", "[.long][fsi]") {
  runPeriodicAsShipped("configs/turek-hron-fsi3.yaml", 3500, 7.0);
}
