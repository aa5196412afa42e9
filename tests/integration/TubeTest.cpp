// The 1D elastic tube coupled end to end (launcher, coupler, systole-fluid tube-1d,
// systole-solid tube-wall-1d) against the monolithic solver of the same discrete equations.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Transport.hpp"
#include "fluid-solver/model/MonolithicTube1d.hpp"
#include "fluid-solver/model/Tube1d.hpp"
#include "fluid-solver/model/Tube1dSettings.hpp"
#include "solid-solver/model/TubeWall1d.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

using namespace systole::test;

namespace {

struct Deviation {
  double pressure = 0.0; ///< max |p - p_ref| / max |p_ref - p0| over windows and watch points
  double area = 0.0;     ///< max |a - a_ref| / max |a_ref - a0|
};

/// Compares the coupled run's watch points (vertices 0, 50, 100) with the monolithic run.
Deviation compareWithMonolithic(const std::string& scene, const std::string& out,
                                double dt = 0.01, int steps = 20) {
  const auto settings = systole::fluid::Tube1dSettings::fromScene(scene, "Fluid");
  const auto reference = systole::fluid::runMonolithic(settings, dt, steps);
  Deviation d;
  double pScale = 0.0, aScale = 0.0;
  for (const auto& s : reference)
    for (int v : {0, 50, 100}) {
      pScale = std::max(pScale, std::abs(s.pressure[v] - settings.wall.pressure));
      aScale = std::max(aScale, std::abs(s.area[v] - settings.wall.area));
    }
  const std::vector<std::pair<std::string, int>> watch = {{"inlet", 0}, {"middle", 50}, {"outlet", 100}};
  for (const auto& [name, vertex] : watch) {
    auto csv = readCsv(out + "/watch-" + name + ".csv");
    REQUIRE(csv["Pressure"].size() == reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) {
      CHECK(csv["time"][k] == Approx(reference[k].time));
      d.pressure = std::max(d.pressure, std::abs(csv["Pressure"][k] - reference[k].pressure[vertex]) / pScale);
      d.area = std::max(d.area, std::abs(csv["CrossSectionLength"][k] - reference[k].area[vertex]) / aScale);
    }
  }
  UNSCOPED_INFO("scales: pressure " << pScale << ", area " << aScale);
  return d;
}

} // namespace

/// Runs the implicit tube scene with both convergence limits set to `tolerance`.
Deviation runImplicit(const std::string& name, const std::string& tolerance,
                      const std::string& relaxation) {
  const std::string out = freshDir(name);
  std::ifstream in(source("tests/integration/scenes/tube-implicit.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find("relative: 1.0e-5"); at != std::string::npos;
       at = text.find("relative: 1.0e-5", at + 1))
    text.replace(at, 16, "relative: " + tolerance);
  text.replace(text.find("relaxation: 0.01"), 16, "relaxation: " + relaxation);
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << text;
  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 240);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  CHECK_THAT(run.out, Catch::Contains("unconverged   0 windows"));
  return compareWithMonolithic(scene, out);
}

TEST_CASE("tube-1d serial-implicit converges to the monolithic reference as the tolerance shrinks",
          "[integration][tube]") {
  // The partitioned run solves the monolithic equations up to the coupling residual, so its
  // deviation from the monolithic run must shrink with the convergence limit. The constant factor
  // (error / residual) is large with relaxation 0.01: iterates creep, so a small change per
  // iteration still leaves a larger distance to the fixed point.
  // The tight run relaxes less (0.04, still below the stability limit of about 0.05) so that it
  // reaches its limit in a few hundred iterations per window.
  const Deviation loose = runImplicit("tube-implicit-5", "1.0e-5", "0.01");
  const Deviation tight = runImplicit("tube-implicit-8", "1.0e-8", "0.04");
  WARN("deviation from monolithic, tolerance 1e-5: pressure " << loose.pressure << " area " << loose.area);
  WARN("deviation from monolithic, tolerance 1e-8: pressure " << tight.pressure << " area " << tight.area);
  CHECK(loose.area > 0.0); // an exact match would mean the comparison compared nothing
  CHECK(loose.pressure < 2e-3);
  CHECK(loose.area < 2e-3);
  CHECK(tight.pressure < loose.pressure / 100);
  CHECK(tight.area < loose.area / 100);
}

/// The staggered (serial-explicit) scheme run in one process with the same models: fluid with the
/// area of the previous window, then the wall with the fluid's new pressure.
std::vector<systole::fluid::TubeSnapshot> runStaggered(const std::string& scene, double dt, int steps) {
  const auto fluidSettings = systole::fluid::Tube1dSettings::fromScene(scene, "Fluid");
  const auto wallSettings = systole::solid::TubeWall1dSettings::fromScene(scene, "Solid");
  systole::fluid::Tube1d fluid(fluidSettings);
  systole::solid::TubeWall1d wall(wallSettings);
  std::vector<double> area(fluid.vertexCount(), wallSettings.wall.area), pressure(area.size());
  std::vector<systole::fluid::TubeSnapshot> result;
  for (int k = 0; k < steps; ++k) {
    fluid.step(dt, area);
    const auto& state = fluid.state();
    for (std::size_t i = 0; i < pressure.size(); ++i) pressure[i] = state.pressure[i];
    wall.solve(pressure, area);
    result.push_back({state.time, {}, pressure, area, 0});
  }
  return result;
}

TEST_CASE("tube-1d serial-explicit: the staggered scheme exactly, and near the monolithic reference",
          "[integration][tube][transport]") {
  const std::string out = freshDir("tube-explicit" + transportSuffix());
  const std::string scene = sceneFor(source("tests/integration/scenes/tube-explicit.yaml"), out);
  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  const auto staggered = runStaggered(scene, 0.01, 20);
  const auto monolithic = systole::fluid::runMonolithic(
      systole::fluid::Tube1dSettings::fromScene(scene, "Fluid"), 0.01, 20);
  double vsStaggered = 0.0, vsMonolithic = 0.0, scale = 0.0;
  for (const auto& [name, vertex] : std::vector<std::pair<std::string, int>>{{"inlet", 0}, {"middle", 50}, {"outlet", 100}}) {
    auto csv = readCsv(out + "/watch-" + name + ".csv");
    REQUIRE(csv["Pressure"].size() == 20);
    for (std::size_t k = 0; k < 20; ++k) {
      scale = std::max(scale, std::abs(monolithic[k].pressure[vertex]));
      vsStaggered = std::max(vsStaggered, std::abs(csv["Pressure"][k] - staggered[k].pressure[vertex]));
      vsMonolithic = std::max(vsMonolithic, std::abs(csv["Pressure"][k] - monolithic[k].pressure[vertex]));
    }
  }
  WARN("explicit: |coupled - staggered| " << vsStaggered / scale << ", |coupled - monolithic| "
                                           << vsMonolithic / scale << " (relative to max |p|)");
  // The coupled run is the staggered scheme: same arithmetic, the watch CSV keeps 12 digits.
  CHECK(vsStaggered / scale < 1e-10);
  // Staggering keeps the wall one window behind the flow. In window 1 the fluid sees the rigid
  // tube (7 % above the monolithic pressure, a start-up error that does not shrink with the
  // window), later the lag; measured 2.3 % of max |p| overall. Bound: 5 %.
  CHECK(vsMonolithic / scale > 1e-4); // it is a different scheme: an exact match would be a bug
  CHECK(vsMonolithic / scale < 0.05);
}
