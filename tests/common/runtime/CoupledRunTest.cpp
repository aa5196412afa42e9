// The solvers' one coupled loop (common/runtime/CoupledRun.hpp) against a scripted coupling: an
// implicit scheme whose windows converge at the second iteration, two model steps per window.
// The model sees save at each window start, restore after each rejected iteration, the window
// end only when accepted, and its outputs written after every step and as initial data.
#include "common/runtime/CoupledRun.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

namespace {

struct Coupling {
  double window = 1.0;
  int windows = 2, window_ = 0, iteration = 1;
  double elapsed = 0;
  bool ongoing = true, writeCheckpoint = true, readCheckpoint = false, complete = false;
  std::vector<std::string> calls;

  bool requiresInitialData() const { return true; }
  int getDataDimensions(const std::string&, const std::string& name) const { return name == "In" ? 2 : 1; }
  void writeData(const std::string&, const std::string& name, const std::vector<std::int32_t>& ids,
                 const std::vector<double>& values) {
    REQUIRE(values.size() == ids.size());
    calls.push_back("write " + name + " " + std::to_string(values.front()));
  }
  void initialize() { calls.push_back("initialize"); }
  bool isCouplingOngoing() const { return ongoing; }
  bool requiresWritingCheckpoint() { return std::exchange(writeCheckpoint, false); }
  bool requiresReadingCheckpoint() { return std::exchange(readCheckpoint, false); }
  bool isTimeWindowComplete() const { return complete; }
  double getMaxTimeStepSize() const { return window - elapsed; }
  void readData(const std::string&, const std::string& name, const std::vector<std::int32_t>& ids,
                double time, std::vector<double>& values) const {
    REQUIRE(name == "In");
    REQUIRE(values.size() == 2 * ids.size());
    REQUIRE(time <= getMaxTimeStepSize());
    for (double& v : values) v = 10.0 * window_ + iteration;
  }
  void advance(double dt) {
    elapsed += dt;
    complete = false;
    if (elapsed < window * (1 - 1e-12)) return;
    elapsed = 0;
    if (iteration == 1) {
      iteration = 2;
      readCheckpoint = true;
      return;
    }
    iteration = 1;
    complete = writeCheckpoint = true;
    ongoing = ++window_ < windows;
  }
  void finalize() { calls.push_back("finalize"); }
};

struct Recorder : systole::runtime::CoupledModel {
  std::vector<std::string>& log;
  double state = 0, saved = 0, input = 0;
  explicit Recorder(std::vector<std::string>& calls) : log(calls) {}
  void save() override { saved = state, log.push_back("save"); }
  void restore() override { state = saved, log.push_back("restore"); }
  double stepSize(double remaining) const override { return systole::runtime::stepWithin(remaining, 0.5); }
  std::string inputName() const override { return "In"; }
  void setInputs(const std::vector<double>& values, double, double) override { input = values.at(1); }
  void step(double dt) override {
    state += dt * input;
    log.push_back("step " + std::to_string(input));
  }
  std::vector<systole::runtime::CouplingData> outputs() const override { return {{"Out", {state, state}}}; }
  void windowComplete(bool last) override { log.push_back(last ? "window (last)" : "window"); }
};

} // namespace

TEST_CASE("coupled run: checkpoints, repeated windows and completed windows", "[common][runtime]") {
  Coupling coupling;
  Recorder model(coupling.calls);
  systole::runtime::runCoupled(coupling, model, "M", {7, 8});
  const std::vector<std::string> expected{
      "write Out 0.000000", "initialize",
      // window 0, iteration 1 (rejected), then 2 (accepted)
      "save", "step 1.000000", "write Out 0.500000", "step 1.000000", "write Out 1.000000", "restore",
      "step 2.000000", "write Out 1.000000", "step 2.000000", "write Out 2.000000", "window",
      // window 1
      "save", "step 11.000000", "write Out 7.500000", "step 11.000000", "write Out 13.000000", "restore",
      "step 12.000000", "write Out 8.000000", "step 12.000000", "write Out 14.000000", "window (last)",
      "finalize"};
  CHECK(coupling.calls == expected);
}

TEST_CASE("coupled run: a step within a window takes a remainder a rounding error too long whole",
          "[common][runtime]") {
  using systole::runtime::stepWithin;
  CHECK(stepWithin(1.0, 0.3) == 0.3);
  CHECK(stepWithin(0.2, 0.3) == 0.2);
  CHECK(stepWithin(0.3 * (1 + 1e-12), 0.3) == 0.3 * (1 + 1e-12));
}
