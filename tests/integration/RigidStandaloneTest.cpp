// `systole-rigid --standalone` on the demo scene configs/rigid-hinged-plate.yaml: the leaflet opens
// to its stop, is held there, closes onto its seat; and settings errors exit 2 with file:line.
#include "tests/integration/support/Processes.hpp"
#include "tests/support/Csv.hpp"

#include <fstream>
#include <sstream>

using namespace systole::test;

TEST_CASE("systole-rigid --standalone runs configs/rigid-hinged-plate.yaml", "[integration][rigid]") {
  const std::string out = freshDir("rigid-standalone");
  const std::string scene = source("configs/rigid-hinged-plate.yaml");
  auto check = runToEnd(bin("systole-rigid"), {"--standalone", scene, "--participant", "Leaflet", "--check"}, {}, 30);
  INFO(check.err);
  REQUIRE(check.status.success());
  auto run = runToEnd(bin("systole-rigid"), {"--standalone", scene, "--participant", "Leaflet"},
                      {{"SYSTOLE_OUTPUT_DIR", out}}, 60);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());

  const auto trajectory = readCsv(out + "/trajectory-leaflet.csv");
  REQUIRE(trajectory.count("angle"));
  const std::vector<double>& time = trajectory.at("time");
  const std::vector<double>& angle = trajectory.at("angle");
  REQUIRE(time.size() == 401);
  CHECK(time.back() == Approx(0.4));
  const double open = 1.4835;
  std::size_t opened = 0;
  while (opened < angle.size() && angle[opened] != open) ++opened;
  INFO("fully open at t = " << (opened < time.size() ? time[opened] : -1.0) << " s");
  REQUIRE(opened < angle.size());
  CHECK(time[opened] < 0.05);
  // Held open until the moment turns (t = 0.25 s onwards), then closed and seated.
  for (std::size_t n = opened; n < angle.size() && time[n] < 0.25; ++n) CHECK(angle[n] == open);
  for (double a : angle) CHECK((a >= 0.0 && a <= open));
  CHECK(angle.back() == 0.0);
}

TEST_CASE("systole-rigid reports settings errors with file:line and exits 2", "[integration][rigid]") {
  const std::string dir = freshDir("rigid-bad-settings");
  const std::string scene = dir + "/scene.yaml";
  std::ofstream(scene) << "scene: bad\ntime: {window: 0.1, end: 1}\nparticipants:\n  R:\n"
                          "    solver: systole-rigid\n    model: rigid-6dof\n    mesh: M\n"
                          "    settings:\n      bodies:\n        - {name: b, mass: -1, inertia: [1, 1, 1], spin: 2}\n";
  auto run = runToEnd(bin("systole-rigid"), {"--standalone", scene, "--participant", "R"}, {}, 30);
  CHECK(run.status == systole::launcher::ExitStatus::exited(2));
  CHECK_THAT(run.err, Catch::Contains("scene.yaml:10: participants.R.settings.bodies[0].mass: must be > 0"));
  CHECK_THAT(run.err, Catch::Contains("unknown key 'spin'"));
  // A coupled run needs a surface: caught by --check already.
  auto coupled = runToEnd(bin("systole-rigid"), {"--scene", scene, "--participant", "R", "--check"}, {}, 30);
  CHECK(coupled.status == systole::launcher::ExitStatus::exited(2));
}
