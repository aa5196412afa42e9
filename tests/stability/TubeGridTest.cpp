// The stability suite: the elastic tube over wall stiffness x window size, for every acceleration.
// Smaller windows and softer walls strengthen the added-mass effect that makes partitioned
// iteration diverge. The quasi-Newton methods must converge everywhere and give the monolithic
// answer; a relaxation above its stability limit must be reported as divergence (non-zero exit,
// a message that says so), never end with garbage.
#include "tests/stability/TubeRuns.hpp"

#include <algorithm>

using namespace systole::test;

namespace {
const std::vector<double> kStiffness = {1e3, 1e4, 1e5};
// Windows per case: the same 0.025 s of simulated time at every window size... except that the
// smallest window would need 40 windows; the added-mass effect is visible from the first.
const std::vector<std::pair<double, int>> kWindows = {{0.01, 5}, {0.0025, 10}, {0.000625, 20}};

const char* kIls = "    method: iqn-ils\n    data: [CrossSectionLength]\n    initial-relaxation: 0.01\n"
                   "    complement-relaxation: 0.05\n"
                   "    columns: 50\n    reuse-windows: 8\n    filter: {type: qr2, limit: 1.0e-3}";
const char* kImvj = "    method: iqn-imvj\n    data: [CrossSectionLength]\n    initial-relaxation: 0.01\n"
                    "    complement-relaxation: 0.05\n"
                    "    filter: {type: qr2, limit: 1.0e-3}\n    restart: {mode: last-window, chunk-windows: 8}";
// complement-relaxation 0.05: the first quasi-Newton steps of window 1, with one or two columns,
// take a full fixed-point step on the rest of the residual, and at the softest wall that step
// leaves the tube law's range (measured with 1.0: IQN-ILS fails at E = 1e3, window 0.000625;
// IQN-IMVJ also at window 0.0025; both in window 1). Relaxing that part makes all 18 points
// converge; it costs iterations where the full step was safe (E = 1e4, window 0.01: 5.8 -> 8.2).
const char* kAitken = "    method: aitken\n    data: [CrossSectionLength]\n    initial-relaxation: 0.01";
const char* kPlain = "    method: constant\n    data: [CrossSectionLength]\n    relaxation: 1.0";

// Arrangement: the wall runs first and the fluid's pressure is accelerated. With the classic
// arrangement (fluid first, cross-section accelerated, as in configs/elastic-tube-1d.yaml) the
// first iteration of a window hands the wall the rigid-tube pressure (about 940 Pa, while the
// true pressure is a few Pa at small windows because the wave has barely entered the tube); the
// wall turns it into a large area change and the iteration leaves the tube law's range at the
// softer walls and smaller windows (measured: 3 of 9 grid points fail). Relaxing the pressure
// instead keeps the wall's input small from the start: 8 of 9 converge.
double amplitudeFor(double) { return 3.0; }

std::string caseName(const char* method, double e, double w) {
  std::ostringstream n;
  n << "stability-" << method << "-" << e << "-" << w;
  return n.str();
}
} // namespace

/// Either a converged run that matches the monolithic reference, or a clean stop that says the
/// iteration diverged: non-zero exit, a message, no NaN in any output.
/// `mayStall`: the method may end windows unconverged at max-iterations (reported as such in
/// iterations.csv, and then not compared with the reference).
void checkHonest(const TubeResult& r, double tolerance, bool mayStall = false) {
  CHECK(r.finiteOutputs);
  if (r.success) {
    const bool allConverged = std::all_of(r.converged.begin(), r.converged.end(), [](int c) { return c == 1; });
    if (!mayStall) CHECK(allConverged);
    if (allConverged) CHECK(r.deviation < tolerance);
  } else {
    CHECK_THAT(r.log, Catch::Contains("diverged"));
  }
}

TEST_CASE("quasi-Newton converges in every window and matches the monolithic reference",
          "[stability]") {
  // max-iterations 100 (the classic scene has 40): the first window at the smallest windows
  // needs up to ~45 (window 1 starts without any secant history).
  for (const auto& [method, block] : std::vector<std::pair<const char*, const char*>>{{"iqn-ils", kIls}, {"iqn-imvj", kImvj}})
    for (double e : kStiffness)
      for (const auto& [window, windows] : kWindows) {
        const TubeResult r = runTube(caseName(method, e, window), {e, window, windows, block, amplitudeFor(e), 100});
        long total = 0;
        for (long k : r.iterations) total += k;
        WARN(method << " E=" << e << " window=" << window << ": "
                    << (r.success ? "converged, " : "stopped, ")
                    << (r.iterations.empty() ? 0.0 : double(total) / r.iterations.size())
                    << " iterations/window, deviation " << r.deviation);
        INFO(method << " E=" << e << " window=" << window << "\n" << r.log);
        // Coupling tolerance 1e-5 relative on both data; a converged quasi-Newton run solves the
        // monolithic equations up to about that residual (measured: below 3e-6 everywhere).
        checkHonest(r, 1e-4);
        CHECK(r.success);
        CHECK(r.iterations.size() == static_cast<std::size_t>(windows));
      }
}

TEST_CASE("plain Gauss-Seidel is reported as divergence, Aitken converges or says so",
          "[stability]") {
  for (double e : kStiffness)
    for (const auto& [window, windows] : kWindows) {
      const TubeResult plain = runTube(caseName("plain", e, window), {e, window, windows, kPlain, amplitudeFor(e)});
      INFO("plain E=" << e << " window=" << window << "\n" << plain.log);
      WARN("plain Gauss-Seidel E=" << e << " window=" << window << ": "
                                    << (plain.success ? "converged" : "stopped"));
      checkHonest(plain, 1e-4, true);
      // The added-mass effect makes plain Gauss-Seidel diverge for the classic wall and softer.
      if (e <= 1e4) CHECK_FALSE(plain.success);

      const TubeResult aitken = runTube(caseName("aitken", e, window), {e, window, windows, kAitken, amplitudeFor(e), 300});
      INFO("aitken\n" << aitken.log);
      WARN("aitken E=" << e << " window=" << window << ": " << (aitken.success ? "converged" : "stopped")
                        << ", deviation " << aitken.deviation);
      // Relaxation methods creep: a small change per iteration leaves a larger distance to the
      // fixed point (constant relaxation 0.01 measured 6.5e-4 in the integration test).
      checkHonest(aitken, 2e-3, true);
    }
}
