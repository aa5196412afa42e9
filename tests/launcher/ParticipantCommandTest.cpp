// A participant with ranks: N runs as its own mpirun job; over mpi-port the run shares the
// coupler's ompi-server, but its --check must not (the server's URI does not exist yet).
#include "ParticipantCommand.hpp"
#include "tests/launcher/TestSupport.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace systole;
using namespace systole::launcher;
using namespace systole::launcher::test;

TEST_CASE("ranks: N wraps the solver in mpirun; only the run gets the coupler's ompi-server",
          "[launcher][ParticipantCommand]") {
  TempDir bin;
  const std::string mpirun = writeScript(bin.file("mpirun"), "exit 0\n");
  const ExecutableResolver resolver(bin.path().string(), "");
  config::Scene scene;
  scene.coupler.listen = "mpi-port";
  config::ParticipantSettings fluid;
  fluid.name = "Fluid";
  fluid.ranks = 2;
  auto wrapped = [&](bool forCheck) {
    ParticipantCommand command{"Fluid", "/opt/bin/fluid", {"--scene", "/s.yaml"}, std::nullopt};
    wrapForRanks(command, fluid, scene, "/runs/r1", resolver, forCheck);
    return command;
  };
  const ParticipantCommand run = wrapped(false), check = wrapped(true);
  CHECK(run.executable == mpirun);
  CHECK(run.args == std::vector<std::string>{"-np", "2", "--oversubscribe", "--ompi-server",
                                             "file:/runs/r1/.systole/ompi-server.uri",
                                             "/opt/bin/fluid", "--scene", "/s.yaml"});
  CHECK(check.args == std::vector<std::string>{"-np", "2", "--oversubscribe", "/opt/bin/fluid",
                                               "--scene", "/s.yaml"});
  scene.coupler.listen = "tcp://127.0.0.1:0"; // over TCP neither needs the server
  const ParticipantCommand overTcp = wrapped(false); // one command: begin() and end() of the same args
  CHECK(std::count(overTcp.args.begin(), overTcp.args.end(), "--ompi-server") == 0);
  fluid.ranks = 1; // one rank: unchanged
  CHECK(wrapped(false).executable == "/opt/bin/fluid");
}
