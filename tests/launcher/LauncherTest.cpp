// The whole orchestration, with shell scripts standing in for the coupler and the solvers. Every
// script ends by itself within 20 s, so even a broken launcher cannot hang these tests for long.
#include "Launcher.hpp"
#include "tests/launcher/TestSupport.hpp"
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace systole;
using namespace systole::launcher;
using namespace systole::launcher::test;
using systole::test::readText;

namespace {

/// A scene of fake participants whose scripts live in `dir`.
class FakeRun {
public:
  FakeRun() {
    scene.file = writeFile(dir.file("scene.yaml"), "# stands in for the scene; the fakes do not read it\n");
    scene.name = "fake";
    scene.time = {0.1, 1.0, 10};
    scene.coupler.connectTimeout = 5.0;
    scene.output.dir = dir.file("out");
    options.ownDirectory = dir.path().string();
    options.searchPath = "/usr/bin:/bin";
    options.out = &out;
    options.err = &err;
    options.killGrace = 1.0;
  }

  /// A coupler script; `body` runs after it recorded its pid.
  void coupler(const std::string& body) {
    options.couplerExecutable = writeScript(dir.file("coupler.sh"), "echo $$ > " + dir.file("coupler.pid") + "\n" + body);
  }
  /// A participant whose --check passes (prints its argv on stderr) and whose run is `body`.
  void participant(const std::string& name, const std::string& body, const std::string& check = "exit 0\n") {
    std::string script = "for a in \"$@\"; do if [ \"$a\" = --check ]; then\n" + check + "fi; done\n" +
                         "echo $$ > " + dir.file(name + ".pid") + "\n" + body;
    config::ParticipantSettings p;
    p.name = name;
    p.solver = name + ".sh"; // a bare name: found in the launcher's own directory
    writeScript(dir.file(p.solver), script);
    scene.participants[name] = p;
    scene.participantOrder.push_back(name);
  }

  int run() {
    auto start = std::chrono::steady_clock::now();
    int code = Launcher(options).run(scene);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return code;
  }
  pid_t pid(const std::string& name) { return readPid(dir.file(name + ".pid"), 0.1); }
  bool gone(const std::string& name) {
    pid_t p = pid(name);
    return p > 0 && processGone(p);
  }

  TempDir dir;
  config::Scene scene;
  LauncherOptions options;
  std::ostringstream out, err;
  double seconds = 0.0;
};

const std::string listening = "echo '@systole listening tcp://127.0.0.1:45678'\n";

bool contains(const std::ostringstream& stream, const std::string& text) {
  return stream.str().find(text) != std::string::npos;
}

} // namespace

TEST_CASE("Launcher stops everything when one participant fails", "[launcher][Launcher]") {
  FakeRun run;
  run.coupler(listening + "echo '@systole progress window=1 windows=10 time=0.1 iterations=3 converged=1'\n"
                          "echo 'coupler log' >&2\nsleep 20\n");
  run.participant("Fluid", "echo \"env $SYSTOLE_COUPLER $SYSTOLE_PARTICIPANT ${#SYSTOLE_TOKEN}\"\nsleep 20\n");
  run.participant("Solid", "sleep 0.5\necho 'error: matrix is singular' >&2\nexit 1\n");
  config::QuantitySettings tip;
  tip.name = "tip";
  tip.file = "watch-tip.csv";
  tip.column = "Displacement_y";
  run.scene.output.quantities = {tip};

  CHECK(run.run() == exitFailure);
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  CHECK(run.seconds < 5.0);
  CHECK(contains(run.err, "Solid exited with code 1"));
  CHECK(contains(run.err, "[Solid] error: matrix is singular"));
  CHECK(contains(run.err, "[coupler] coupler log"));
  CHECK(contains(run.out, "[Fluid] env tcp://127.0.0.1:45678 Fluid 32"));
  CHECK(contains(run.out, "window 1/10"));
  CHECK(contains(run.out, "scene fake: FAILED (Solid exited with code 1 in window 2)"));
  CHECK(contains(run.out, "Fluid         was killed by SIGTERM (stopped by the launcher)"));
  CHECK(run.gone("Fluid"));
  CHECK(run.gone("coupler"));
  // A failed run's files end early: its quantities are not judged.
  CHECK(contains(run.out, "  quantities    not computed: the run did not finish (systole quantities " + run.scene.file +
                              " computes them from what it wrote)\n"));
  CHECK_FALSE(std::filesystem::exists(run.dir.file("out/quantities.csv")));
}

TEST_CASE("Launcher's verdict names the participant the coupler reported, not the first to exit",
          "[launcher][Launcher]") {
  // After a cut link the participant on the other side of the coupler often exits first (it
  // lost the coupler); the coupler's own message says which link broke.
  FakeRun run;
  run.coupler(listening + "echo '@systole progress window=1 windows=10 time=0.1 iterations=3 converged=1'\n"
                          "sleep 0.8\necho '[coupler] error: participant '\\''Solid'\\'' lost: no data or "
                          "heartbeat for 3 s in window 2' >&2\nexit 1\n");
  run.participant("Fluid", "sleep 0.3\necho 'error: lost the coupler' >&2\nexit 1\n");
  run.participant("Solid", "sleep 20\n");

  CHECK(run.run() == exitFailure);
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  CHECK(contains(run.err, "Fluid exited with code 1"));
  CHECK(contains(run.out, "scene fake: FAILED (coupler: participant 'Solid' lost: no data or heartbeat"));
  CHECK(run.gone("Solid"));
}

TEST_CASE("Launcher --quiet shows only error lines, and the culprit's last lines", "[launcher][Launcher]") {
  FakeRun run;
  run.options.quiet = true;
  run.coupler(listening + "echo 'coupler chatter' >&2\nsleep 20\n");
  run.participant("Fluid", "echo 'fluid chatter'\nsleep 20\n");
  run.participant("Solid", "echo 'assembling'\nsleep 0.3\necho 'error: diverged' >&2\nexit 4\n");
  CHECK(run.run() == exitFailure);
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  CHECK_FALSE(contains(run.out, "chatter"));
  CHECK_FALSE(contains(run.err, "chatter"));
  CHECK(contains(run.err, "[Solid] error: diverged"));
  CHECK(contains(run.err, "Solid exited with code 4"));
  CHECK(contains(run.err, "  [Solid] assembling"));
}

TEST_CASE("Launcher runs a scene to the end and sums it up", "[launcher][Launcher]") {
  FakeRun run;
  run.coupler(listening +
              "for k in 1 2 3; do echo \"@systole progress window=$k windows=3 time=0.$k iterations=$((k+1)) converged=1\"; done\n"
              "echo '@systole bogus line'\n"
              "echo '@systole summary windows=3 iterations=9 unconverged=0 wall=0.2'\n"
              "echo \"args $1\" >&2\nsleep 0.3\n");
  run.participant("Fluid", "echo \"argv $*\"\necho '[Fluid:0] info: tagged' >&2\nprintf 'no newline'\n");
  run.participant("Solid", "exit 0\n");
  run.scene.time.windows = 3;

  CHECK(run.run() == exitOk);
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  std::string scene = std::filesystem::absolute(run.scene.file).string();
  CHECK(contains(run.out, "scene OK: 2 participants, 3 windows"));
  CHECK(contains(run.err, "[coupler] args " + scene));
  CHECK(contains(run.out, "[Fluid] argv --scene " + scene + " --participant Fluid"));
  CHECK(contains(run.out, "[Fluid] no newline"));
  CHECK(contains(run.err, "\n[Fluid:0] info: tagged\n")); // not tagged twice
  CHECK(contains(run.out, "[coupler] @systole bogus line"));
  CHECK(contains(run.out, "window 3/3"));
  CHECK(contains(run.out, "scene fake: finished"));
  CHECK(contains(run.out, "iterations    9 total, 3.0 per window"));
  CHECK(contains(run.out, "unconverged   0 windows"));
  CHECK(contains(run.out, "output        " + run.dir.file("out")));
  CHECK(contains(run.out, "coupler       exited with code 0"));
  CHECK(contains(run.out, "Solid         exited with code 0"));
}

TEST_CASE("Launcher prints the time split, then the quantities once every process exited", "[launcher][Launcher]") {
  FakeRun run;
  // The coupler writes the watch file; the participant exits last, after appending a row: the
  // quantities must see it (they are computed after every process exited).
  const std::string watch = run.dir.file("out/watch-tip.csv");
  run.coupler(listening + "mkdir -p " + run.dir.file("out") + "\nprintf 'window,time,Displacement_y\\n1,0.1,1\\n2,0.2,3\\n' > " +
              watch + "\n"
              "echo '@systole progress window=3 windows=3 time=0.3 iterations=2 converged=1'\n"
              "echo '@systole timing windows=3 wall=0.2 solve.Fluid=0.15 mapping=0.01 acceleration=0 convergence=0.01 "
              "waiting=0.03 overlapping=0'\n"
              "echo '@systole summary windows=3 iterations=6 unconverged=0 wall=0.25'\n");
  run.participant("Fluid", "sleep 0.3\nprintf '3,0.3,2\\n' >> " + watch + "\n");
  run.scene.time.windows = 3;
  run.scene.output.watch.push_back({"tip", "M", {0, 0, 0}});
  config::QuantitySettings peak;
  peak.name = "peak";
  peak.file = "watch-tip.csv";
  peak.column = "Displacement_y";
  peak.reduce = config::Reduction::Max;
  peak.reference = 3.0;
  peak.tolerance = 0.01;
  config::QuantitySettings last = peak;
  last.name = "last";
  last.reduce = config::Reduction::Final;
  run.scene.output.quantities = {peak, last};

  CHECK(run.run() == exitOk); // a failed quantity does not fail the run: `systole quantities` judges
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  const std::string out = run.out.str();
  const auto summary = out.find("scene fake: finished");
  const auto split = out.find("  time split    over 3 windows, 0.2 s: Fluid solve 75 %, mapping 5 %, acceleration 0 %, "
                              "convergence 5 %, waiting/transfer 15 %\n");
  const auto table = out.find("  quantities    1 of 2 pass (" + run.dir.file("out") + "/quantities.csv)\n");
  CHECK(summary != std::string::npos);
  CHECK(split != std::string::npos);
  CHECK(table != std::string::npos);
  CHECK(summary < split);
  CHECK(split < table);
  CHECK(contains(run.out, "    peak  3      3          0 %     1 %        pass\n"));
  CHECK(contains(run.out, "    last  2      3          33.3 %  1 %        FAIL\n"));
  CHECK(readText(run.dir.file("out/quantities.csv")) ==
        "name,value,reference,relative_error,tolerance,pass,note\n"
        "peak,3,3,0,0.01,1,\n"
        "last,2,3,0.3333333333,0.01,0,\n");
}

TEST_CASE("Launcher quantities recomputes from an output directory: exit 0, 3 or 2", "[launcher][Launcher]") {
  TempDir dir;
  const std::string scene = writeFile(dir.file("scene.yaml"), R"(scene: q
time: {window: 0.1, end: 0.3}
participants:
  A: {solver: a, mesh: MA}
  B: {solver: b, mesh: MB}
coupling:
  scheme: serial-explicit
  order: [A, B]
  exchange: [{data: Pressure, from: A, to: B}]
output:
  dir: )" + dir.file("out") + R"(
  quantities:
    - {name: p-end, file: forces.csv, column: fx, reduce: final, reference: 2, tolerance: 0.01}
)");
  std::filesystem::create_directories(dir.file("out"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  writeFile(dir.file("out/forces.csv"), "time,fx\n0.1,1\n0.2,2\n");
  writeFile(dir.file("elsewhere/forces.csv"), "time,fx\n0.1,1\n0.2,2.5\n");
  std::ostringstream out, err;
  LauncherOptions options;
  options.out = &out;
  options.err = &err;
  Launcher launcher(options);
  CHECK(launcher.quantities(scene, "") == exitOk);
  CHECK(out.str().find("    p-end  2      2          0 %    1 %        pass\n") != std::string::npos);
  CHECK(std::filesystem::exists(dir.file("out/quantities.csv")));
  out.str("");
  CHECK(launcher.quantities(scene, dir.file("elsewhere")) == exitQuantityFailed);
  CHECK(out.str().find("    p-end  2.5    2          25 %   1 %        FAIL\n") != std::string::npos);
  CHECK(std::filesystem::exists(dir.file("elsewhere/quantities.csv")));
  out.str("");
  CHECK(launcher.quantities(scene, dir.file("nowhere")) == exitQuantityFailed);
  CHECK(err.str().find("systole: no output directory " + dir.file("nowhere") +
                       " (run the scene first, or pass --output DIR)") != std::string::npos);
  CHECK(out.str().find("FAIL: cannot read " + dir.file("nowhere") + "/forces.csv: No such file or directory") !=
        std::string::npos);

  err.str("");
  const std::string bad = writeFile(dir.file("bad.yaml"), readText(scene) + "    - {name: x, file: f.csv, column: fx, reduce: avg}\n");
  CHECK(launcher.quantities(bad, "") == exitConfigError);
  CHECK(err.str().find("bad.yaml:14: output.quantities[1].reduce: 'avg' is not one of") != std::string::npos);
  err.str("");
  CHECK(launcher.check(bad) == exitConfigError); // `systole check` reports them before any run
  CHECK(err.str().find("bad.yaml:14: output.quantities[1].reduce: 'avg' is not one of") != std::string::npos);
  err.str("");
  std::string none = readText(scene);
  none = none.substr(0, none.find("  quantities:"));
  CHECK(launcher.quantities(writeFile(dir.file("none.yaml"), none), "") == exitConfigError);
  CHECK(err.str() == dir.file("none.yaml") + ": output.quantities: the scene defines no quantities; add e.g. {name: tip, "
                     "file: watch-tip.csv, column: Displacement_y, reduce: max}\n");
}

TEST_CASE("Launcher check reports solver config errors and missing solvers", "[launcher][Launcher]") {
  FakeRun run;
  run.coupler("touch " + run.dir.file("coupler-started") + "\n");
  run.participant("Fluid", "exit 0\n", "echo 'scene.yaml:7: participants.Fluid.settings.nu: must be > 0' >&2\nexit 2\n");
  run.participant("Solid", "exit 0\n");
  run.scene.participants["Solid"].solver = "systole-no-such-solver";

  CHECK(Launcher(run.options).check(run.scene) == exitConfigError);
  CHECK(contains(run.err, "participant 'Solid': solver 'systole-no-such-solver' not found"));
  run.scene.participants["Solid"].solver = "Solid.sh";
  run.err.str("");
  CHECK(run.run() == exitConfigError);
  CHECK(contains(run.err, "scene.yaml:7: participants.Fluid.settings.nu: must be > 0"));
  CHECK_FALSE(contains(run.out, "scene OK"));
  CHECK_FALSE(std::filesystem::exists(run.dir.file("coupler-started")));

  FakeRun crash;
  crash.participant("Fluid", "exit 0\n", "exit 5\n");
  CHECK(Launcher(crash.options).check(crash.scene) == exitFailure);
  CHECK(contains(crash.err, "participant 'Fluid': "));
  CHECK(contains(crash.err, "--check exited with code 5"));
}

TEST_CASE("Launcher check loads the scene file and reports loader errors", "[launcher][Launcher]") {
  std::ostringstream out, err;
  LauncherOptions options;
  options.out = &out;
  options.err = &err;
  CHECK(Launcher(options).check("/nonexistent/scene.yaml") == exitConfigError);
  CHECK(err.str().find("/nonexistent/scene.yaml") != std::string::npos);
}

TEST_CASE("Launcher reports a coupler that exits before listening", "[launcher][Launcher]") {
  FakeRun run;
  run.options.quiet = true;
  run.coupler("echo 'cannot bind 127.0.0.1:1' >&2\nexit 3\n");
  run.participant("Fluid", "exit 0\n");
  CHECK(run.run() == exitFailure);
  INFO("stderr:\n" << run.err.str());
  CHECK(contains(run.err, "coupler exited with code 3 before it reported its address"));
  CHECK(contains(run.err, "[coupler] cannot bind 127.0.0.1:1"));
  CHECK(contains(run.out, "Fluid         did not start"));
  CHECK(run.pid("Fluid") < 0);
}

TEST_CASE("Launcher gives up on a coupler that never listens", "[launcher][Launcher]") {
  FakeRun run;
  run.scene.coupler.connectTimeout = 0.5;
  run.coupler("sleep 20\n");
  run.participant("Fluid", "exit 0\n");
  CHECK(run.run() == exitFailure);
  CHECK(run.seconds < 4.0);
  CHECK(contains(run.err, "coupler did not report its address within 0.5 s (coupler.connect-timeout)"));
  CHECK(run.gone("coupler"));
}

TEST_CASE("Launcher kills a participant that outlives the coupler", "[launcher][Launcher]") {
  FakeRun run;
  run.options.participantGrace = 0.5;
  run.coupler(listening + "sleep 0.2\n");
  run.participant("Fluid", "sleep 20\n");
  CHECK(run.run() == exitFailure);
  INFO("stderr:\n" << run.err.str());
  CHECK(run.seconds < 5.0);
  CHECK(contains(run.err, "Fluid was still running 0.5 s after the coupler finished"));
  CHECK(run.gone("Fluid"));
}

TEST_CASE("Launcher forwards SIGTERM, escalates to SIGKILL, and exits 143", "[launcher][Launcher]") {
  FakeRun run;
  run.options.killGrace = 0.5;
  run.coupler(listening + "sleep 20\n");
  // $PPID is this test process, i.e. the launcher.
  run.participant("Fluid", "sleep 0.3\nkill -TERM $PPID\nsleep 20\n");
  run.participant("Stubborn", "trap '' TERM\nsleep 20\n");
  CHECK(run.run() == 128 + SIGTERM);
  INFO("stdout:\n" << run.out.str() << "\nstderr:\n" << run.err.str());
  CHECK(run.seconds < 5.0);
  CHECK(contains(run.err, "received SIGTERM; stopping all processes"));
  CHECK(contains(run.out, "interrupted by SIGTERM"));
  CHECK(contains(run.out, "Stubborn      was killed by SIGKILL"));
  CHECK(run.gone("Fluid"));
  CHECK(run.gone("Stubborn"));
  CHECK(run.gone("coupler"));
}
