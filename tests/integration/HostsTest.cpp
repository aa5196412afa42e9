// Runs across hosts: the coupler, the fluid (systole-fluid tube-1d) and the solid
// (systole-solid tube-wall-1d) each in its own network namespace, started by `systole run` from
// the root namespace through `remote-command: ip netns exec {host} {command}` (ssh's stand-in),
// over TCP on 10.77.0.0/24. The launcher stays in the root namespace like a user's terminal: it
// talks to its children only through their pipes, never over the network, and this way each
// of the three processes really is "remote" (none shares the launcher's network).
//
// Tagged [.hosts]: hidden from the plain integration run and registered separately as
// integration/hosts/<case> with SKIP_RETURN_CODE 77, since making namespaces needs root.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/NetworkHosts.hpp"

#include <fstream>
#include <sstream>

using namespace systole::test;
namespace launcher = systole::launcher;

namespace {

void replaceAll(std::string& text, const std::string& key, const std::string& value) {
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
}

/// tests/integration/scenes/tube-hosts.yaml with the host names set to the namespaces.
std::string placedScene(const NetworkHosts& hosts) {
  std::string text = readText(source("tests/integration/scenes/tube-hosts.yaml"));
  replaceAll(text, "coupler-host", hosts.coupler);
  replaceAll(text, "fluid-host", hosts.fluid);
  replaceAll(text, "solid-host", hosts.solid);
  return text;
}

/// The same scene on one host: no host keys, loopback.
std::string localScene() {
  std::stringstream in(readText(source("tests/integration/scenes/tube-hosts.yaml"))), out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("host:") != std::string::npos || line.find("remote-command:") != std::string::npos) continue;
    replaceAll(line, "tcp://10.77.0.1:0", "tcp://127.0.0.1:0");
    out << line << '\n';
  }
  return out.str();
}

std::string writeScene(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/scene.yaml";
  std::ofstream(path) << text;
  return path;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

} // namespace

TEST_CASE("the tube with coupler, fluid and solid on three hosts matches the one-host run bitwise",
          "[.hosts]") {
  NetworkHosts hosts;
  const std::string remote = freshDir("hosts-remote-" + std::to_string(::getpid()));
  const std::string local = freshDir("hosts-local-" + std::to_string(::getpid()));

  auto run = runToEnd(bin("systole"), {"run", writeScene(remote, placedScene(hosts))},
                      {{"SYSTOLE_OUTPUT_DIR", remote}}, 90);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());
  // 10.77.0.1 exists only in the coupler's namespace (a bind elsewhere fails), and the
  // participants reach it only over their veth links: the run did cross "hosts".
  CHECK_THAT(run.err, Catch::Contains("coupler listening on tcp://10.77.0.1:"));

  auto reference = runToEnd(bin("systole"), {"run", writeScene(local, localScene())},
                            {{"SYSTOLE_OUTPUT_DIR", local}}, 90);
  INFO(reference.out << reference.err);
  REQUIRE(reference.status.success());
  // Same arithmetic, same bytes on the wire: where the processes run cannot change a digit.
  for (const std::string name : {"watch-inlet.csv", "watch-outlet.csv"}) {
    const std::string there = readText(remote + "/" + name);
    CHECK(there.size() > 100);
    CHECK(there == readText(local + "/" + name));
  }
}

TEST_CASE("a link cut mid-run: every process exits non-zero, saying why, within peer-timeout",
          "[.hosts]") {
  NetworkHosts hosts;
  const std::string out = freshDir("hosts-cut-" + std::to_string(::getpid()));
  std::string text = placedScene(hosts);
  replaceAll(text, "end: 0.2", "end: 1000"); // 10^5 windows: far longer than the test
  const std::string scene = writeScene(out, text);
  const launcher::Environment env{{"SYSTOLE_OUTPUT_DIR", out}};
  const double peerTimeout = 3.0; // coupler.peer-timeout in the scene

  SECTION("each process on its own") {
    const auto placed = [&](const std::string& host, std::vector<std::string> command) {
      command.insert(command.begin(), {"netns", "exec", host});
      return command;
    };
    Running coupler("/usr/sbin/ip", placed(hosts.coupler, {bin("systole-coupler"), scene}), env);
    coupler.waitForLine("@systole listening tcp://10.77.0.1:", 20);
    Running fluid("/usr/sbin/ip",
                  placed(hosts.fluid, {bin("systole-fluid"), "--scene", scene, "--participant", "Fluid"}), env);
    Running solid("/usr/sbin/ip",
                  placed(hosts.solid, {bin("systole-solid"), "--scene", scene, "--participant", "Solid"}), env);
    coupler.waitForLine("@systole progress window=20 ", 30);
    const auto cut = Clock::now();
    hosts.cut(hosts.fluid);
    // Everyone notices within peer-timeout plus one watchdog period; 3 s on top for the
    // exits on a loaded 2-core machine.
    const double bound = peerTimeout + 3.0;
    auto fluidEnd = fluid.finish(bound);
    const double fluidAfter = since(cut);
    auto couplerEnd = coupler.finish(bound - since(cut) + 0.5);
    const double couplerAfter = since(cut);
    auto solidEnd = solid.finish(bound - since(cut) + 0.5);
    const double solidAfter = since(cut);
    WARN("after the cut: fluid exited at " << fluidAfter << " s, coupler " << couplerAfter << " s, solid "
                                           << solidAfter << " s\nfluid: " << fluidEnd.err << "\ncoupler: "
                                           << couplerEnd.err << "\nsolid: " << solidEnd.err);
    for (const auto* end : {&fluidEnd, &couplerEnd, &solidEnd}) {
      CHECK(end->status.kind == launcher::ExitStatus::Kind::Exited);
      CHECK(end->status.value != 0);
    }
    // Not before the timeout either: a cut link gives no end of stream, only silence.
    CHECK(fluidAfter > peerTimeout - 0.5);
    CHECK_THAT(fluidEnd.err, Catch::Contains("lost the coupler"));
    CHECK_THAT(couplerEnd.err, Catch::Contains("participant 'Fluid' lost") && Catch::Contains("no data or heartbeat"));
    CHECK_THAT(solidEnd.err, Catch::Contains("Fluid"));
  }

  SECTION("under the launcher") {
    Running run(bin("systole"), {"run", scene}, env);
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while (run.err().find("coupler listening on tcp://10.77.0.1:") == std::string::npos && Clock::now() < deadline)
      run.pump(50);
    REQUIRE_THAT(run.err(), Catch::Contains("coupler listening on tcp://10.77.0.1:"));
    std::this_thread::sleep_for(std::chrono::seconds(2)); // well into the run
    const auto cut = Clock::now();
    hosts.cut(hosts.fluid);
    auto end = run.finish(peerTimeout + 8.0); // + the launcher's 2 s courtesy and 3 s kill grace
    const double after = since(cut);
    WARN("launcher exited " << after << " s after the cut:\n" << end.out << end.err);
    CHECK(end.status == launcher::ExitStatus::exited(1));
    CHECK(after > peerTimeout - 0.5);
    CHECK_THAT(end.out + end.err, Catch::Contains("lost the coupler") &&
                                      Catch::Contains("participant 'Fluid' lost") && Catch::Contains("FAILED"));
  }
}
