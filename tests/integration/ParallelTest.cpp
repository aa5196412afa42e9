// Parallel participants: the solver dummies and the 1D elastic tube on 2 MPI ranks each (mpirun,
// started by `systole run`) against the same scenes on 1 rank. Each rank registers a contiguous half of its mesh; the coupler
// assembles the halves into the one mesh it maps. The arithmetic of the coupler does not depend
// on how the mesh arrived (same vertex order, same values), so the results must be bitwise equal.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Transport.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace systole::test;
namespace launcher = systole::launcher;

namespace {

/// iterations.csv without its wall-clock column (the only column allowed to differ).
std::string withoutWallTime(const std::string& csv) {
  std::stringstream in(csv), out;
  for (std::string line; std::getline(in, line);) out << line.substr(0, line.rfind(',')) << '\n';
  return out.str();
}

launcher::Environment mpiEnvironment(const std::string& out) {
  launcher::Environment env{{"SYSTOLE_OUTPUT_DIR", out}};
  // Open MPI refuses root without these; this CI image runs as root.
  if (::geteuid() == 0) {
    env.push_back({"OMPI_ALLOW_RUN_AS_ROOT", "1"});
    env.push_back({"OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1"});
  }
  return env;
}

/// Runs `sceneText` through the launcher in a fresh directory; returns the directory and sets
/// `log` to the run's output.
std::string runScene(const std::string& name, const std::string& sceneText, std::string& log,
                     bool dummies = true) {
  const std::string out =
      freshDir(name + transportSuffix() + "-" + std::to_string(::getpid()));
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << withTestTransport(sceneText);
  auto run = runToEnd(bin("systole"), {"run", scene}, mpiEnvironment(out), 90);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  if (dummies) CHECK_THAT(run.out + run.err, Catch::Contains("every window matched the fixed point"));
  log = run.out + run.err;
  return out;
}

} // namespace

// Over TCP and MPI ports. Over MPI ports this case failed about 1 run in 4 in CI: the coupler's
// heartbeats stalled while it accepted the other participant, and the first to connect timed
// out at peer-timeout (fixed: connect-timeout bounds the start, see ChannelOptions); and two
// mpi-port runs starting at once on one machine hang in Open MPI (ctest runs them one at a
// time, RESOURCE_LOCK in tests/CMakeLists.txt).
TEST_CASE("solver dummies on 2 ranks per participant reproduce the 1-rank run bitwise",
          "[integration][parallel][transport]") {
  const std::string parallel = readText(source("configs/solverdummies-parallel.yaml"));
  std::string serial = parallel;
  for (auto at = serial.find(", ranks: 2"); at != std::string::npos; at = serial.find(", ranks: 2"))
    serial.erase(at, 10);
  REQUIRE(serial != parallel);

  std::string log;
  const std::string one = runScene("dummies-1rank", serial, log);
  const std::string two = runScene("dummies-2ranks", parallel, log);
  // The coupler assembled each mesh from two parts (its log line per mesh says so).
  CHECK_THAT(log, Catch::Contains("'DummyCpp-Mesh' of 'DummyCpp': 10 vertices from 2 ranks") &&
                      Catch::Contains("'DummyC-Mesh' of 'DummyC': 10 vertices from 2 ranks"));
  for (const std::string watch : {"origin", "far-end", "c-origin"}) {
    INFO("watch point " << watch);
    const std::string a = readText(one + "/watch-" + watch + ".csv");
    const std::string b = readText(two + "/watch-" + watch + ".csv");
    CHECK(std::count(a.begin(), a.end(), '\n') == 11); // header + 10 windows
    CHECK(a == b);
  }
  CHECK(withoutWallTime(readText(one + "/iterations.csv")) ==
        withoutWallTime(readText(two + "/iterations.csv")));
}

// The fluid (tube-1d) gathers the area and solves the whole tube on every rank; the wall
// (tube-wall-1d) solves only its share. The coupler sees the 1-rank meshes in the 1-rank order,
// so mapping, IQN-ILS and convergence do the same arithmetic: bitwise equal outputs.
TEST_CASE("tube-1d on 2 ranks per participant reproduces the 1-rank run bitwise",
          "[integration][parallel][transport]") {
  // The whole scene (100 windows, IQN-ILS reusing 8 windows): about 2 s a run.
  const std::string parallel = readText(source("configs/elastic-tube-1d-parallel.yaml"));
  std::string serial = parallel;
  for (auto at = serial.find("    ranks: 2\n"); at != std::string::npos; at = serial.find("    ranks: 2\n"))
    serial.erase(at, 13);
  REQUIRE(serial != parallel);

  std::string log;
  const std::string one = runScene("tube-1rank", serial, log, false);
  const std::string two = runScene("tube-2ranks", parallel, log, false);
  CHECK_THAT(log, Catch::Contains("'Fluid-Nodes' of 'Fluid': 101 vertices from 2 ranks") &&
                      Catch::Contains("'Solid-Nodes' of 'Solid': 101 vertices from 2 ranks"));
  for (const std::string watch : {"inlet", "middle", "outlet"}) {
    INFO("watch point " << watch);
    const std::string a = readText(one + "/watch-" + watch + ".csv");
    const std::string b = readText(two + "/watch-" + watch + ".csv");
    CHECK(std::count(a.begin(), a.end(), '\n') == 101); // header + 100 windows
    CHECK(a == b);
  }
  const std::string iterations = withoutWallTime(readText(one + "/iterations.csv"));
  CHECK(iterations == withoutWallTime(readText(two + "/iterations.csv")));
  // The coupling really iterated (a case that converged at once would compare little).
  const auto columns = readCsv(one + "/iterations.csv");
  REQUIRE(columns.at("iterations").size() == 100);
  for (double n : columns.at("iterations")) CHECK(n > 1);
}

TEST_CASE("a participant started with the wrong number of ranks is refused, naming the key",
          "[integration][parallel]") {
  // DummyC declares 2 ranks; started alone (1 rank) it must stop before connecting, exit 2.
  const std::string out = freshDir("wrong-ranks");
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << readText(source("configs/solverdummies-parallel.yaml"));
  auto run = runToEnd(bin("systole-dummy-c"), {"--scene", scene, "--participant", "DummyC"},
                      {{"SYSTOLE_OUTPUT_DIR", out}}, 20);
  CHECK(run.status == launcher::ExitStatus::exited(2));
  CHECK_THAT(run.err, Catch::Contains("participants.DummyC.ranks") && Catch::Contains("mpirun -np 2"));
}
