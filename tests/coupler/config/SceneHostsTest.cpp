// Placing the coupler and participants on hosts (issue 8): host:, remote-command:, and the check
// that participants elsewhere are handed an address they can reach.
#include "common/Error.hpp"
#include "coupler/config/SceneLoader.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace systole::config;

namespace {

// `fluid` lines start at line 7, `solid` ones at line 10 (+ the fluid lines), `coupler` at line 15
// (+ both).
std::string scene(const std::string& coupler, const std::string& fluid = "", const std::string& solid = "") {
  return "scene: tube\n"
         "time: {window: 0.1, end: 1.0}\n"
         "participants:\n"
         "  Fluid:\n"
         "    solver: systole-fluid\n"
         "    mesh: Fluid-Nodes\n" +
         fluid +
         "  Solid:\n"
         "    solver: systole-solid\n"
         "    mesh: Solid-Nodes\n" +
         solid +
         "coupling:\n"
         "  scheme: serial-explicit\n"
         "  order: [Fluid, Solid]\n"
         "  exchange:\n"
         "    - {data: Pressure, from: Fluid, to: Solid}\n" +
         coupler;
}

std::string errorOf(const std::string& text) {
  try {
    loadSceneFromString(text, "t.yaml");
  } catch (const systole::ConfigError& e) {
    return e.what();
  }
  FAIL("the scene loaded without error");
  return {};
}

} // namespace

TEST_CASE("host and remote-command keys load, per participant and for the coupler", "[scene][hosts]") {
  const Scene s = loadSceneFromString(
      scene("coupler: {host: head, listen: 'tcp://10.77.0.1:0', remote-command: 'ip netns exec {host} {command}'}\n",
            "    host: node1\n", "    host: me@node2\n    remote-command: ssh -p 2222 {host} {shell-command}\n"),
      "t.yaml");
  CHECK(s.coupler.host == "head");
  CHECK(s.coupler.remoteCommand == "ip netns exec {host} {command}");
  CHECK(s.participants.at("Fluid").host == "node1");
  CHECK(s.participants.at("Fluid").remoteCommand.empty()); // falls back to the coupler's
  CHECK(s.participants.at("Solid").host == "me@node2");
  CHECK(s.participants.at("Solid").remoteCommand == "ssh -p 2222 {host} {shell-command}");
}

TEST_CASE("without hosts everything runs on the launcher's host, over loopback", "[scene][hosts]") {
  const Scene s = loadSceneFromString(scene(""), "t.yaml");
  CHECK(s.coupler.host.empty());
  CHECK(s.coupler.remoteCommand == "ssh {host} {shell-command}");
  CHECK(s.participants.at("Fluid").host.empty());
  // All on one (remote) host: loopback is fine there too.
  CHECK_NOTHROW(loadSceneFromString(scene("coupler: {host: a}\n", "    host: a\n", "    host: a\n"), "t.yaml"));
}

TEST_CASE("a participant on another host than the coupler needs a reachable listen address",
          "[scene][hosts]") {
  CHECK(errorOf(scene("coupler: {listen: 'tcp://127.0.0.1:0'}\n", "    host: node1\n")) ==
        "t.yaml:16: coupler.listen: participant 'Fluid' runs on host 'node1', the coupler on the "
        "launcher's host, but coupler.listen is 'tcp://127.0.0.1:0'; listen on an address of the "
        "coupler's host the others can reach, e.g. tcp://10.77.0.1:0");
  // No listen key: the message points at the host that needs it.
  CHECK_THAT(errorOf(scene("", "", "    host: node2\n")),
             Catch::StartsWith("t.yaml:10: participants.Solid.host: participant 'Solid' runs on host 'node2'"));
  // The coupler moved away, a participant stayed.
  CHECK_THAT(errorOf(scene("coupler: {host: head}\n", "    host: head\n")),
             Catch::StartsWith("t.yaml:16: coupler.host: participant 'Solid' runs on the launcher's host, the "
                               "coupler on host 'head', but coupler.listen is 'tcp://127.0.0.1:0'"));
  CHECK_THAT(errorOf(scene("coupler: {listen: 'tcp://0.0.0.0:0'}\n", "    host: n\n")),
             Catch::Contains("coupler.listen is 'tcp://0.0.0.0:0'"));
  // IPv6 loopback and wildcard too (TcpAddress reads the host without its brackets).
  CHECK_THAT(errorOf(scene("coupler: {listen: 'tcp://[::1]:0'}\n", "    host: n\n")),
             Catch::Contains("coupler.listen is 'tcp://[::1]:0'"));
  CHECK_THAT(errorOf(scene("coupler: {listen: 'tcp://[::]:7000'}\n", "    host: n\n")),
             Catch::Contains("coupler.listen is 'tcp://[::]:7000'"));
  CHECK_NOTHROW(loadSceneFromString(scene("coupler: {listen: 'tcp://[fd00::1]:0'}\n", "    host: n\n"), "t.yaml"));
  // A malformed listen address is reported once, as such.
  CHECK_THAT(errorOf(scene("coupler: {listen: 'tcp://no port'}\n", "    host: n\n")),
             Catch::Contains("coupler.listen: expected tcp://HOST:PORT") &&
                 !Catch::Contains("runs on host"));
  CHECK_THAT(errorOf(scene("coupler: {listen: mpi-port}\n", "    host: n\n")),
             Catch::Contains("mpi-port works on one host only; use tcp://ADDRESS:0"));
  CHECK_THAT(errorOf(scene("coupler: {listen: unix}\n", "    host: n\n")),
             Catch::Contains("unix works on one host only; use tcp://ADDRESS:0"));
}

TEST_CASE("bad host and remote-command values are named with their line", "[scene][hosts]") {
  CHECK(errorOf(scene("", "    host: 'two words'\n")) ==
        "t.yaml:7: participants.Fluid.host: expected a host name (letters, digits, '.', '-', '_', '@', "
        "':'), got 'two words'");
  CHECK(errorOf(scene("coupler: {remote-command: 'ssh {host}'}\n")) ==
        "t.yaml:15: coupler.remote-command: expected a command with {host} and one {shell-command} or "
        "{command} as a word of its own, e.g. \"ssh {host} {shell-command}\" (ssh hands its words to a "
        "shell: they need quoting) or \"ip netns exec {host} {command}\", got 'ssh {host}'");
  CHECK_THAT(errorOf(scene("", "    remote-command: ssh {host} {command} {shell-command}\n")),
             Catch::StartsWith("t.yaml:7: participants.Fluid.remote-command: expected a command with"));
  CHECK_THAT(errorOf(scene("", "    remote-command: ssh {host} x{shell-command}\n")),
             Catch::StartsWith("t.yaml:7: participants.Fluid.remote-command: expected a command with"));
  CHECK_THAT(errorOf(scene("", "    remote-command: \"sh -c '{command}' {host}\"\n")),
             Catch::StartsWith("t.yaml:7: participants.Fluid.remote-command: expected a command with"));
  CHECK_THAT(errorOf(scene("", "    remote-command: ssh node {command}\n")),
             Catch::StartsWith("t.yaml:7: participants.Fluid.remote-command:"));
}
