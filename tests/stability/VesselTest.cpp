// The stability suite on the 3D elastic vessel (configs/vessel-pressure-wave.yaml on coarse copies
// of its meshes, the first 2 ms): blood and wall weigh nearly the same (ρs/ρf = 1.2), the
// added-mass case that makes plain partitioned iteration diverge. The quasi-Newton methods must
// converge in every window; plain Gauss–Seidel, constant relaxation and Aitken must either
// converge or stop with the coupler's divergence message; no run may write NaN.
#include "tests/integration/support/VesselRuns.hpp"
#include "tests/stability/TubeRuns.hpp" // readRows: NaN-checked CSV rows

#include <algorithm>

using namespace systole::test;

namespace {

struct VesselResult {
  bool success = false;
  std::string log;
  std::vector<double> iterations, converged;
  bool finiteOutputs = true;
};

VesselResult runVessel(const std::string& name, const std::string& acceleration,
                       std::vector<std::pair<std::string, std::string>> overrides = {}) {
  const std::string out = freshDir("stability-vessel-" + name);
  overrides.insert(overrides.end(), {{"time.end", "0.002"},
                                     {"coupling.acceleration", acceleration},
                                     {"coupling.max-iterations", "100"}, // Aitken: up to ~60
                                     {"output.quantities", "[]"}});
  const std::string scene = vesselVariant(out, withoutFieldOutput(overrides), true);
  const auto run = runToEnd(bin("systole"), {"run", scene, "--quiet"}, {}, 280);
  VesselResult r;
  r.success = run.status.success();
  r.log = run.out + run.err;
  const auto table = readRows(out + "/iterations.csv", r.finiteOutputs);
  for (const auto& row : table.rows) {
    r.iterations.push_back(row.at(2));
    r.converged.push_back(row.at(3));
  }
  for (const auto& [station, z] : vesselStations()) readRows(out + "/watch-" + station + ".csv", r.finiteOutputs);
  return r;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

} // namespace

TEST_CASE("vessel: quasi-Newton converges in every window", "[stability]") {
  for (const char* acceleration :
       {"{method: iqn-ils, data: [Displacement], initial-relaxation: 0.1, reuse-windows: 30, columns: 300}",
        "{method: iqn-imvj, data: [Displacement], initial-relaxation: 0.1}"}) {
    const VesselResult r = runVessel(std::string(acceleration).substr(9, 8), acceleration);
    INFO(acceleration << "\n" << r.log);
    WARN(acceleration << ": " << mean(r.iterations) << " iterations per window");
    CHECK(r.success);
    CHECK(r.finiteOutputs);
    CHECK(r.iterations.size() == 20);
    CHECK(std::all_of(r.converged.begin(), r.converged.end(), [](double c) { return c == 1; }));
  }
}

TEST_CASE("vessel: parallel-implicit with IQN-ILS on both data converges in every window", "[stability]") {
  // The scene's parallel variant: both solvers at once, both data accelerated and converged.
  const VesselResult r = runVessel(
      "parallel", "{method: iqn-ils, data: [Displacement, Traction], initial-relaxation: 0.1, reuse-windows: 30, columns: 300}",
      {{"coupling.scheme", "parallel-implicit"},
       {"coupling.convergence", "[{data: Displacement, relative: 1.0e-5}, {data: Traction, relative: 1.0e-5}]"}});
  INFO(r.log);
  WARN("parallel-implicit: " << mean(r.iterations) << " iterations per window"); // 19.1 measured (serial: 8.9)
  CHECK(r.success);
  CHECK(r.finiteOutputs);
  CHECK(r.iterations.size() == 20);
  CHECK(std::all_of(r.converged.begin(), r.converged.end(), [](double c) { return c == 1; }));
}

TEST_CASE("vessel: Gauss-Seidel, constant relaxation and Aitken converge or report divergence",
          "[stability]") {
  for (const auto& [name, acceleration] : std::vector<std::pair<std::string, std::string>>{
           {"plain", "{method: constant, data: [Displacement], relaxation: 1.0}"},
           {"constant", "{method: constant, data: [Displacement], relaxation: 0.1}"},
           {"aitken", "{method: aitken, data: [Displacement], initial-relaxation: 0.1}"}}) {
    const VesselResult r = runVessel(name, acceleration);
    INFO(name << "\n" << r.log);
    const auto error = r.log.find("error:");
    WARN(name << ": " << (r.success ? "converged, " : "stopped, ") << mean(r.iterations) << " iterations per window"
              << (error == std::string::npos ? "" : "; " + r.log.substr(error, r.log.find('\n', error) - error)));
    CHECK(r.finiteOutputs);
    if (r.success) CHECK(std::all_of(r.converged.begin(), r.converged.end(), [](double c) { return c == 1; }));
    else CHECK_THAT(r.log, Catch::Contains("diverged"));
    // The added-mass effect: plain Gauss-Seidel cannot converge here.
    if (name == "plain") CHECK_FALSE(r.success);
  }
}
