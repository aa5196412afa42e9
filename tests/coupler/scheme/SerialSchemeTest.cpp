// The serial schemes driven by in-process participants (no sockets): a linear fixed-point problem
// whose solution is known, so convergence, relaxation, the checkpoint protocol and the failure
// paths are checked against exact values.
#include "coupler/config/SceneLoader.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/scheme/CouplingScheme.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <unistd.h>

using namespace systole;

namespace {

std::string sceneText(const std::string& scheme, const std::string& extra) {
  return "scene: fixed-point\n"
         "time: {window: 0.1, end: 0.5}\n"
         "participants:\n"
         "  A: {solver: a, mesh: MA}\n"
         "  B: {solver: b, mesh: MB}\n"
         "coupling:\n"
         "  scheme: " + scheme + "\n"
         "  order: [A, B]\n"
         "  exchange:\n"
         "    - {data: Pressure, from: A, to: B}\n"
         "    - {data: CrossSectionLength, from: B, to: A}\n" + extra;
}

/// What this process writes to stderr (the log) while it lives.
class StderrCapture {
public:
  StderrCapture() : file_(std::tmpfile()), saved_(::dup(2)) {
    std::fflush(stderr);
    ::dup2(::fileno(file_), 2);
  }
  ~StderrCapture() {
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    std::fclose(file_);
  }
  std::string text() {
    std::fflush(stderr);
    std::string all;
    std::rewind(file_);
    for (int c; (c = std::fgetc(file_)) != EOF;) all += static_cast<char>(c);
    return all;
  }

private:
  std::FILE* file_;
  int saved_;
};

/// A writes p = 0.5 a + 1 + t, B writes a = slope p + 2 (per vertex). Records every Step.
struct FakeParticipants : scheme::SchemeIo {
  double slope = -1.5;
  std::function<double(double)> override; ///< replaces B's law when set
  std::map<std::string, std::vector<protocol::Step>> steps;
  std::map<std::string, std::optional<protocol::Advance>> pending;

  void sendStep(const std::string& who, const protocol::Step& step) override {
    steps[who].push_back(step);
    if (step.action == protocol::StepAction::Finish) return;
    REQUIRE(step.data.size() == 1);
    const auto& in = step.data[0].values;
    protocol::DataBlock out;
    out.dimension = 1;
    const double t = static_cast<double>(step.window) * step.windowSize + step.windowSize;
    for (double v : in) {
      if (who == "A") out.values.push_back(0.5 * v + 1 + t);
      else out.values.push_back(override ? override(v) : slope * v + 2);
    }
    out.mesh = who == "A" ? "MA" : "MB";
    out.data = who == "A" ? "Pressure" : "CrossSectionLength";
    pending[who] = protocol::Advance{step.window, {out}};
  }
  protocol::Advance awaitAdvance(const std::string& who) override {
    REQUIRE(pending[who].has_value());
    auto advance = *pending[who];
    pending[who].reset();
    return advance;
  }
};

struct Recorder : scheme::WindowObserver {
  std::vector<scheme::WindowReport> reports;
  void onWindow(const scheme::WindowReport& r) override { reports.push_back(r); }
};

struct Fixture {
  config::Scene scene;
  mesh::Mesh ma, mb;
  std::vector<scheme::CouplingData> data;
  FakeParticipants io;
  Recorder recorder;

  explicit Fixture(const std::string& text) : scene(config::loadSceneFromString(text, "test.yaml")) {
    ma.name = "MA";
    ma.owner = "A";
    ma.coordinates = {0, 0, 0, 1, 0, 0, 2, 0, 0};
    mb = ma;
    mb.name = "MB";
    mb.owner = "B";
    mb.coordinates = {2, 0.1, 0, 1, 0.1, 0, 0, 0.1, 0}; // same x, reversed, offset: not matching
    for (const auto& e : scene.coupling.exchanges) {
      scheme::CouplingData d;
      d.settings = e;
      d.source = e.from == "A" ? &ma : &mb;
      d.target = e.from == "A" ? &mb : &ma;
      d.mapping = mapping::makeMapping(e.mapping);
      d.mapping->compute(*d.source, *d.target);
      d.allocate();
      data.push_back(std::move(d));
    }
  }
  long run() {
    return scheme::makeScheme(scene, data, io, recorder)->run();
  }
  /// a* of window w: a = slope (0.5 a + 1 + t) + 2.
  double fixedPointArea(double t) const {
    return (io.slope * (1 + t) + 2) / (1 - 0.5 * io.slope);
  }
};

const std::string implicitTail = "  convergence: [{data: CrossSectionLength, relative: 1.0e-12},"
                                 " {data: Pressure, relative: 1.0e-12}]\n"
                                 "  max-iterations: 200\n";

} // namespace

TEST_CASE("serial-implicit with constant relaxation converges to the fixed point", "[scheme]") {
  Fixture f(sceneText("serial-implicit", implicitTail +
                                             "  acceleration: {method: constant, relaxation: 0.5,"
                                             " data: [CrossSectionLength]}\n"));
  CHECK(f.run() == 0);
  REQUIRE(f.recorder.reports.size() == 5);
  for (const auto& r : f.recorder.reports) {
    CHECK(r.converged);
    // Relaxed contraction factor |1 - 0.5 (1 + 0.75)| = 0.125: ~13 iterations for 1e-12.
    CHECK(r.iterations >= 5);
    CHECK(r.iterations <= 20);
  }
  const auto& area = f.data[1].output;
  for (int i = 0; i < 3; ++i) CHECK(area[i] == Approx(f.fixedPointArea(0.5)).epsilon(1e-10));
  // The checkpoint protocol: every window begins with writeCheckpoint, every repeat says so.
  const auto& stepsA = f.io.steps["A"];
  CHECK(stepsA.front().writeCheckpoint);
  long newWindows = 0, repeats = 0;
  for (const auto& s : stepsA) {
    if (s.action == protocol::StepAction::NewWindow) {
      ++newWindows;
      CHECK(s.writeCheckpoint);
    }
    if (s.action == protocol::StepAction::RepeatWindow) {
      ++repeats;
      CHECK_FALSE(s.writeCheckpoint);
    }
  }
  CHECK(newWindows == 5);
  long iterations = 0;
  for (const auto& r : f.recorder.reports) iterations += r.iterations;
  CHECK(repeats == iterations - 5);
  CHECK(stepsA.back().action == protocol::StepAction::Finish);
  CHECK(f.io.steps["B"].back().action == protocol::StepAction::Finish);
}

TEST_CASE("serial-implicit without relaxation diverges and says so", "[scheme]") {
  // Contraction factor |slope * 0.5| = 1.5 > 1: plain Gauss–Seidel cannot converge.
  const std::string tail = "  convergence: [{data: CrossSectionLength, relative: 1.0e-8}]\n"
                           "  max-iterations: 20\n";
  Fixture f(sceneText("serial-implicit", tail));
  f.io.slope = -3.0;
  CHECK_THROWS_WITH(f.run(), Catch::Contains("coupling diverged in window 1") &&
                                 Catch::Contains("grew in each of the last 8 iterations") &&
                                 Catch::Contains("add coupling.acceleration"));
  // With divergence detection off, the windows run to max-iterations and are counted.
  Fixture quiet(sceneText("serial-implicit",
                          tail + "  divergence: {growing-iterations: 0, growth-factor: 0}\n"));
  quiet.io.slope = -3.0;
  std::string log;
  {
    StderrCapture capture;
    CHECK(quiet.run() == 5);
    log = capture.text();
  }
  for (const auto& r : quiet.recorder.reports) {
    CHECK_FALSE(r.converged);
    CHECK(r.iterations == 20);
  }
  // Only the first three of the five are logged (each line would wake the launcher); the third
  // says so.
  std::size_t lines = 0;
  for (std::size_t at = log.find("did not converge"); at != std::string::npos;
       at = log.find("did not converge", at + 1))
    ++lines;
  CHECK(lines == 3);
  CHECK_THAT(log, Catch::Contains("window 3 did not converge in 20 iterations") &&
                      Catch::Contains("further unconverged windows are not logged"));
  CHECK_THAT(log, !Catch::Contains("window 4 did not converge"));
}

TEST_CASE("on-max-iterations: abort stops the run with a message", "[scheme]") {
  Fixture f(sceneText("serial-implicit", "  convergence: [{data: CrossSectionLength, relative: 1.0e-8}]\n"
                                         "  max-iterations: 3\n  on-max-iterations: abort\n"));
  f.io.slope = -3.0;
  CHECK_THROWS_WITH(f.run(), Catch::Contains("window 1 did not converge in 3 iterations"));
}

TEST_CASE("serial-explicit runs each window once, staggered", "[scheme]") {
  Fixture f(sceneText("serial-explicit", ""));
  CHECK(f.run() == 0);
  REQUIRE(f.recorder.reports.size() == 5);
  for (const auto& r : f.recorder.reports) CHECK(r.iterations == 1);
  for (const auto& s : f.io.steps["A"]) CHECK_FALSE(s.writeCheckpoint);
  // Window 1: A reads a = 0 (no initial data), writes p = 1.1; B writes a = -1.5 * 1.1 + 2.
  CHECK(f.io.steps["A"][1].data[0].values[0] == Approx(-1.5 * 1.1 + 2));
}

TEST_CASE("a participant writing NaN stops the run naming it", "[scheme]") {
  Fixture f(sceneText("serial-implicit", implicitTail));
  f.io.override = [](double) { return std::nan(""); };
  CHECK_THROWS_WITH(f.run(), Catch::Contains("participant 'B'") && Catch::Contains("non-finite") &&
                                 Catch::Contains("CrossSectionLength") && Catch::Contains("window 1"));
}

TEST_CASE("parallel-implicit with IQN-ILS on both data converges to the fixed point", "[scheme]") {
  Fixture f(sceneText("parallel-implicit", implicitTail +
                                               "  acceleration: {method: iqn-ils, data: [Pressure, "
                                               "CrossSectionLength], initial-relaxation: 0.5}\n"));
  f.io.slope = -3.0; // plain Jacobi iteration diverges (factor 1.5)
  CHECK(f.run() == 0);
  for (const auto& r : f.recorder.reports) {
    CHECK(r.converged);
    CHECK(r.iterations <= 8); // 2 unknowns per vertex, linear: a few secant steps
  }
  for (int i = 0; i < 3; ++i) CHECK(f.data[1].output[i] == Approx(f.fixedPointArea(0.5)).epsilon(1e-9));
  // Both participants get every Step at once (Jacobi): equal step counts.
  CHECK(f.io.steps["A"].size() == f.io.steps["B"].size());
}

TEST_CASE("divergence stops the run with a message naming data, writer and window", "[scheme]") {
  Fixture f(sceneText("serial-implicit", "  convergence: [{data: CrossSectionLength, relative: 1.0e-8}]\n"
                                         "  max-iterations: 100\n"
                                         "  acceleration: {method: constant, relaxation: 0.9, "
                                         "data: [CrossSectionLength]}\n"));
  f.io.slope = -3.0; // relaxed factor |1 - 0.9 * 2.5| = 1.25: grows every iteration
  CHECK_THROWS_WITH(f.run(), Catch::Contains("coupling diverged in window 1") &&
                                 Catch::Contains("CrossSectionLength (written by B)") &&
                                 Catch::Contains("lower coupling.acceleration.relaxation"));
}

TEST_CASE("residual-relative convergence measures the drop within the window", "[scheme]") {
  Fixture f(sceneText("serial-implicit", "  convergence: [{data: CrossSectionLength, residual-relative: 1.0e-3}]\n"
                                         "  max-iterations: 200\n"
                                         "  acceleration: {method: constant, relaxation: 0.5, "
                                         "data: [CrossSectionLength]}\n"));
  CHECK(f.run() == 0);
  // Factor 0.125 per iteration: 1e-3 takes 4 iterations after the first (0.125^4 = 2.4e-4).
  for (const auto& r : f.recorder.reports) {
    CHECK(r.iterations == 5);
    CHECK(r.residuals[0] < 1e-3);
  }
}

TEST_CASE("parallel-explicit sends everyone the previous window's data", "[scheme]") {
  Fixture f(sceneText("parallel-explicit", ""));
  CHECK(f.run() == 0);
  for (const auto& r : f.recorder.reports) CHECK(r.iterations == 1);
  // Window 2: A reads what B wrote in window 1 (from a = 0: a1 = 2); B reads p1 = 0.5*0 + 1 + 0.1.
  REQUIRE(f.io.steps["A"].size() >= 2);
  CHECK(f.io.steps["A"][1].data[0].values[0] == Approx(2.0));
  CHECK(f.io.steps["B"][1].data[0].values[0] == Approx(1.1));
  for (const auto& s : f.io.steps["B"]) CHECK_FALSE(s.writeCheckpoint);
}

TEST_CASE("the linear predictor starts a window from the extrapolated converged values",
          "[scheme]") {
  // The fixed point a*(t) is linear in t, so from the third window on the extrapolation of the
  // last two converged windows is a* itself: the first iteration converges. Constant prediction
  // (the default) needs the full relaxed iteration in every window. Only B's data is measured:
  // A's is measured against its previous iteration, which in a window's first iteration is the
  // last window's value, so with it no window can end after one iteration.
  const std::string relaxed = "  convergence: [{data: CrossSectionLength, relative: 1.0e-10}]\n"
                              "  max-iterations: 200\n"
                              "  acceleration: {method: constant, relaxation: 0.5,"
                              " data: [CrossSectionLength]}\n";
  Fixture constant(sceneText("serial-implicit", relaxed));
  Fixture linear(sceneText("serial-implicit", relaxed + "  predictor: linear\n"));
  CHECK(constant.run() == 0);
  CHECK(linear.run() == 0);
  REQUIRE(linear.recorder.reports.size() == 5);
  for (std::size_t w = 0; w < 5; ++w) {
    INFO("window " << w + 1);
    CHECK(constant.recorder.reports[w].iterations >= 5);
    // From the third window the prediction is exact up to the last windows' convergence errors
    // (~ the tolerance), so one iteration, or a second when those errors add up just above it.
    if (w < 2) CHECK(linear.recorder.reports[w].iterations == constant.recorder.reports[w].iterations);
    else CHECK(linear.recorder.reports[w].iterations <= 2);
  }
  // What A read at the start of window 3 (0-based 2): 2 a*(0.2) - a*(0.1) = a*(0.3).
  const protocol::Step* third = nullptr;
  for (const auto& s : linear.io.steps["A"])
    if (s.action == protocol::StepAction::NewWindow && s.window == 2) third = &s;
  REQUIRE(third);
  // (to a few times the tolerance, relative to the values' scale ~1: a* itself is small here)
  for (double a : third->data[0].values) CHECK(a == Approx(linear.fixedPointArea(0.3)).margin(1e-9));
  // Both end at the same converged answer.
  for (int i = 0; i < 3; ++i) CHECK(linear.data[1].output[i] == Approx(constant.data[1].output[i]).epsilon(1e-10));
  CHECK_THROWS_WITH(config::loadSceneFromString(sceneText("serial-implicit", relaxed + "  predictor: quadratic\n"), "test.yaml"),
                    Catch::Contains("predictor") && Catch::Contains("linear"));
}
