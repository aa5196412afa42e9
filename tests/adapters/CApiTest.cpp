// The C API in a coupled run: a participant written in C (c_participant.c) against the coupler's
// ParticipantHub, which scripts the windows: a first window repeated once, then a second. What the
// C side's queries answered shows the checkpoint and window-completion contract of
// Participant.hpp, through C.
#include "systole/Participant.hpp"
#include "common/protocol/Messages.hpp"
#include "coupler/config/SceneLoader.hpp"
#include "tests/support/LoopbackHub.hpp"
#include "tests/adapters/support/FluidSolidScene.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <thread>

extern "C" int systole_test_c_participant(const char* scene, char* trace, int room);

using namespace systole;

namespace {

// The other participant, in C++: one step per window, whatever the coupler says.
std::string fluid(const std::string& scene) {
  try {
    Participant p("Fluid", scene);
    const std::vector<double> coordinates = {0, 0, 0, 2, 0, 0};
    std::vector<VertexID> ids(2);
    p.setMeshVertices("Fluid-Nodes", coordinates, ids);
    p.initialize();
    std::vector<double> displacement(6), force(6, 1.0);
    while (p.isCouplingOngoing()) {
      const double dt = p.getMaxTimeStepSize();
      p.readData("Fluid-Nodes", "Displacement", ids, dt, displacement);
      p.writeData("Fluid-Nodes", "Force", ids, force);
      p.advance(dt);
    }
    p.finalize();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

protocol::Step step(protocol::StepAction action, long window) {
  protocol::Step s;
  s.action = action;
  s.window = window;
  s.windowSize = 0.1;
  s.writeCheckpoint = action == protocol::StepAction::NewWindow;
  return s;
}

} // namespace

TEST_CASE("the C API's queries: checkpoints asked once per window, windows complete at their end",
          "[adapter][c-api]") {
  const std::string path = test::writeFluidSolidScene("c-api");
  const config::Scene scene = config::loadScene(path);
  test::LoopbackHub coupler(scene, "c-api-token");
  daemon::ParticipantHub& hub = coupler.hub;

  char trace[512] = {};
  int solidResult = -1;
  std::string fluidError;
  std::thread solid([&] { solidResult = systole_test_c_participant(path.c_str(), trace, sizeof trace); });
  std::thread other([&] { fluidError = fluid(path); });
  try {
    hub.gather(20.0);
    using protocol::StepAction;
    // Window 1, repeated once (not converged), then window 2, then the end.
    for (const auto& [action, window] : {std::pair{StepAction::NewWindow, 0L},
                                         std::pair{StepAction::RepeatWindow, 0L},
                                         std::pair{StepAction::NewWindow, 1L}}) {
      for (const char* p : {"Fluid", "Solid"}) hub.sendStep(p, step(action, window));
      for (const char* p : {"Fluid", "Solid"}) CHECK(hub.awaitAdvance(p).window == window);
    }
    for (const char* p : {"Fluid", "Solid"}) hub.sendStep(p, step(StepAction::Finish, 2));
    hub.finish(20.0);
  } catch (const std::exception& e) {
    hub.abortAll(e.what());
    solid.join();
    other.join();
    FAIL(e.what());
  }
  solid.join();
  other.join();
  CHECK(fluidError.empty());
  INFO(trace);
  REQUIRE(solidResult == 0);
  // Two half steps per window. Writing is asked for at each window's start only (not when it is
  // repeated: the checkpoint stays); reading after the advance that ended a repeated window;
  // complete only after an advance that ended an accepted window (and after initialize()).
  CHECK(std::string(trace) == "v3 d3 c1;"
                              "w11 r00 c0;w00 r11 c0;" // window 1, not converged
                              "w00 r00 c0;w00 r00 c1;" // window 1 again, accepted
                              "w11 r00 c0;w00 r00 c1;"); // window 2, the last
}
