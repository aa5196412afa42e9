// Where a window's time goes (WindowReport::timing), with in-process participants that report
// known solve times and sleep to stand in for the solver and the transfer.
#include "coupler/config/SceneLoader.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/scheme/CouplingScheme.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <thread>

using namespace systole;

namespace {

void sleepFor(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

/// Every participant writes half the mean of what it reads plus its window's number (a contraction:
/// it converges, to another value in every window).
/// `solve(who, iteration)` is what its Advance reports; `sleep(who, iteration)` how long the
/// coupler waits for it.
struct TimedParticipants : scheme::SchemeIo {
  std::map<std::string, std::string> writes; ///< participant -> data it writes
  std::function<double(const std::string&, long)> solve, sleep;
  std::map<std::string, long> iteration; ///< Steps of the current window, per participant
  std::map<std::string, std::optional<protocol::Advance>> pending;

  void sendStep(const std::string& who, const protocol::Step& step) override {
    if (step.action == protocol::StepAction::Finish) return;
    iteration[who] = step.action == protocol::StepAction::NewWindow ? 1 : iteration[who] + 1;
    double in = 0;
    for (const auto& b : step.data) in += b.values[0];
    in /= static_cast<double>(std::max<std::size_t>(1, step.data.size()));
    protocol::Advance a{
        step.window,
        {protocol::DataBlock{
            "M" + who, writes.at(who), 1, {0.5 * in + static_cast<double>(step.window + 1)}}},
        solve(who, iteration[who])};
    pending[who] = a;
  }
  protocol::Advance awaitAdvance(const std::string& who) override {
    REQUIRE(pending[who]);
    sleepFor(sleep(who, iteration[who]));
    auto a = *pending[who];
    pending[who].reset();
    return a;
  }
};

struct Reports : scheme::WindowObserver {
  std::vector<scheme::WindowReport> windows;
  void onWindow(const scheme::WindowReport& r) override { windows.push_back(r); }
};

struct Run {
  config::Scene scene;
  std::map<std::string, mesh::Mesh> meshes;
  std::vector<scheme::CouplingData> data;
  TimedParticipants io;
  Reports reports;

  explicit Run(const std::string& text) : scene(config::loadSceneFromString(text, "timing.yaml")) {
    for (const auto& name : scene.participantOrder) {
      mesh::Mesh m;
      m.name = "M" + name;
      m.owner = name;
      m.coordinates = {0, 0, 0};
      meshes[name] = m;
    }
    for (const auto& e : scene.coupling.exchanges) {
      io.writes[e.from] = e.data;
      scheme::CouplingData d;
      d.settings = e;
      d.source = &meshes.at(e.from);
      d.target = &meshes.at(e.to);
      d.mapping = mapping::makeMapping(e.mapping);
      d.mapping->compute(*d.source, *d.target);
      d.allocate();
      data.push_back(std::move(d));
    }
  }
  void run() { scheme::makeScheme(scene, data, io, reports)->run(); }
};

const std::string kSerial = R"(scene: timing
time: {window: 0.1, end: 0.3}
participants:
  Fluid: {solver: f, mesh: MFluid}
  Solid: {solver: s, mesh: MSolid}
coupling:
  scheme: SCHEME
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid}
    - {data: CrossSectionLength, from: Solid, to: Fluid}
)";

std::string serial(const std::string& scheme, const std::string& extra = "") {
  std::string text = kSerial;
  text.replace(text.find("SCHEME"), 6, scheme);
  return text + extra;
}

double coupled(const scheme::WindowTiming& t) {
  return t.mappingSeconds + t.accelerationSeconds + t.convergenceSeconds;
}

} // namespace

TEST_CASE("serial-implicit: solves are summed over iterations, the columns add up to the wall time",
          "[scheme][timing]") {
  Run run(serial("serial-implicit",
                 "  convergence: [{data: CrossSectionLength, relative: 1.0e-6}]\n"
                 "  acceleration: {method: aitken, data: [CrossSectionLength]}\n"));
  // The fluid's solver takes 8 ms, the solid's 4 ms; each Advance arrives 2 ms after its solve
  // ended (transfer).
  run.io.solve = [](const std::string& who, long) { return who == "Fluid" ? 0.008 : 0.004; };
  run.io.sleep = [&](const std::string& who, long i) { return run.io.solve(who, i) + 0.002; };
  run.run();
  REQUIRE(run.reports.windows.size() == 3);
  for (const auto& r : run.reports.windows) {
    INFO("window " << r.window + 1 << ", " << r.iterations << " iterations, wall "
                   << r.wallSeconds);
    const auto& t = r.timing;
    const double n = static_cast<double>(r.iterations);
    CHECK(r.iterations > 1);
    CHECK(r.participants == std::vector<std::string>{"Fluid", "Solid"});
    REQUIRE(t.solveSeconds.size() == 2);
    CHECK(t.solveSeconds[0] == Approx(0.008 * n));
    CHECK(t.solveSeconds[1] == Approx(0.004 * n));
    CHECK(t.criticalSolveSeconds == Approx(0.012 * n)); // one after the other
    CHECK(t.mappingSeconds > 0);
    CHECK(t.convergenceSeconds > 0);
    CHECK(t.accelerationSeconds > 0);
    // Serial: every part of the window is one of the columns.
    CHECK(t.solveSeconds[0] + t.solveSeconds[1] + coupled(t) + t.waitingSeconds ==
          Approx(r.wallSeconds).epsilon(1e-12));
    // The 2 ms of transfer per Advance are waiting; sleeping may take longer than asked, never
    // less.
    CHECK(t.waitingSeconds >= 2 * 0.002 * n);
    CHECK(r.wallSeconds >= 2 * 0.002 * n + 0.012 * n);
    CHECK(t.waitingSeconds < 2 * 0.002 * n + 0.5); // loose: a loaded machine oversleeps
  }
}

TEST_CASE("explicit schemes spend nothing on convergence or acceleration", "[scheme][timing]") {
  Run run(serial("serial-explicit"));
  run.io.solve = [](const std::string&, long) { return 0.003; };
  run.io.sleep = [](const std::string&, long) { return 0.003; };
  run.run();
  REQUIRE(run.reports.windows.size() == 3);
  for (const auto& r : run.reports.windows) {
    CHECK(r.iterations == 1);
    CHECK(r.timing.convergenceSeconds == 0.0);
    CHECK(r.timing.accelerationSeconds == 0.0);
    CHECK(r.timing.solveSeconds == std::vector<double>{0.003, 0.003});
    CHECK(r.timing.mappingSeconds > 0);
    CHECK(r.timing.solveSeconds[0] + r.timing.solveSeconds[1] + coupled(r.timing) +
              r.timing.waitingSeconds ==
          Approx(r.wallSeconds).epsilon(1e-12));
  }
}

TEST_CASE("parallel-implicit: the critical solve is each iteration's slowest participant",
          "[scheme][timing]") {
  Run run(R"(scene: timing3
time: {window: 0.1, end: 0.2}
participants:
  A: {solver: a, mesh: MA}
  B: {solver: b, mesh: MB}
  C: {solver: c, mesh: MC}
coupling:
  scheme: parallel-implicit
  exchange:
    - {data: Pressure, from: A, to: B}
    - {data: Temperature, from: B, to: C}
    - {data: CrossSectionLength, from: C, to: A}
  convergence:
    - {data: Pressure, relative: 1.0e-6}
    - {data: Temperature, relative: 1.0e-6}
    - {data: CrossSectionLength, relative: 1.0e-6}
)");
  // A is slow in odd iterations, B in even ones, C never: the slowest per iteration always takes
  // 6 ms, more than any participant's own mean (4 ms).
  run.io.solve = [](const std::string& who, long i) {
    if (who == "C") return 0.004;
    return (who == "A") == (i % 2 == 1) ? 0.006 : 0.002;
  };
  // They solve at once: the first Advance the coupler awaits comes after the slowest solve.
  run.io.sleep = [](const std::string& who, long) { return who == "A" ? 0.006 : 0.0; };
  run.run();
  REQUIRE(run.reports.windows.size() == 2);
  for (const auto& r : run.reports.windows) {
    INFO("window " << r.window + 1 << ", " << r.iterations << " iterations, wall "
                   << r.wallSeconds);
    const auto& t = r.timing;
    const long n = r.iterations;
    REQUIRE(n >= 3);
    const long odd = (n + 1) / 2, even = n / 2;
    CHECK(r.participants == std::vector<std::string>{"A", "B", "C"});
    CHECK(t.solveSeconds[0] == Approx(0.006 * odd + 0.002 * even));
    CHECK(t.solveSeconds[1] == Approx(0.002 * odd + 0.006 * even));
    CHECK(t.solveSeconds[2] == Approx(0.004 * n));
    CHECK(t.criticalSolveSeconds == Approx(0.006 * n));
    CHECK(t.criticalSolveSeconds > *std::max_element(t.solveSeconds.begin(), t.solveSeconds.end()));
    // The solve columns overlap: together (12 ms per iteration) they exceed the wall time (6)...
    CHECK(t.solveSeconds[0] + t.solveSeconds[1] + t.solveSeconds[2] + coupled(t) > r.wallSeconds);
    // ...while the critical solve, the coupler's work and the waiting make it up.
    CHECK(t.criticalSolveSeconds + coupled(t) + t.waitingSeconds ==
          Approx(r.wallSeconds).epsilon(1e-12));
    CHECK(t.waitingSeconds < 0.5);
  }
}
