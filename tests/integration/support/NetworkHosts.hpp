#pragma once
// Three "hosts" for the across-hosts tests: network namespaces made by the test and removed with
// it (also when it fails: destructor; after a crash: the next run removes namespaces of dead
// runs by prefix). The coupler's namespace holds a bridge 10.77.0.1/24; the fluid (10.77.0.2)
// and the solid (10.77.0.3) each reach it over their own veth pair, so cutting one link leaves
// the other intact. Names carry the test's pid, so parallel ctest runs never clash; the
// addresses are private and live only inside these namespaces.
#include "tests/integration/support/Processes.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

namespace systole::test {

/// ctest reports this exit code as SKIP (SKIP_RETURN_CODE in tests/CMakeLists.txt).
constexpr int kSkipReturnCode = 77;

class NetworkHosts {
public:
  static constexpr const char* prefix = "systole-it-";

  /// Makes the namespaces, or ends the test executable with kSkipReturnCode when this machine
  /// does not let us (not root, no `ip`, no netns support): a missing privilege must show as
  /// SKIP, never as a pass.
  NetworkHosts() {
    removeStale();
    const std::string pid = std::to_string(::getpid());
    coupler = prefix + pid + "-c";
    fluid = prefix + pid + "-f";
    solid = prefix + pid + "-s";
    if (!ip({"netns", "add", coupler})) {
      WARN("cannot create network namespaces (needs root and iproute2): SKIP");
      std::exit(kSkipReturnCode);
    }
    made_.names.push_back(coupler);
    for (const auto* name : {&fluid, &solid}) {
      REQUIRE(ip({"netns", "add", *name}));
      made_.names.push_back(*name);
    }
    REQUIRE(ip({"-n", coupler, "link", "add", "br0", "type", "bridge"}));
    REQUIRE(ip({"-n", coupler, "addr", "add", "10.77.0.1/24", "dev", "br0"}));
    REQUIRE(ip({"-n", coupler, "link", "set", "br0", "up"}));
    link(fluid, "to-fluid", "10.77.0.2/24");
    link(solid, "to-solid", "10.77.0.3/24");
    for (const auto& name : made_.names) REQUIRE(ip({"-n", name, "link", "set", "lo", "up"}));
  }
  NetworkHosts(const NetworkHosts&) = delete;
  NetworkHosts& operator=(const NetworkHosts&) = delete;

  /// Takes the link of `host` (fluid or solid) down on the host's side: its packets go nowhere,
  /// as with a pulled cable; no end of stream reaches either side.
  void cut(const std::string& host) { REQUIRE(ip({"-n", host, "link", "set", "eth0", "down"})); }

  std::string coupler, fluid, solid;

  /// Runs `ip ARGS`; true when it exited 0.
  static bool ip(const std::vector<std::string>& args) {
    auto run = runToEnd("/usr/sbin/ip", args, {}, 20);
    if (!run.status.success()) UNSCOPED_INFO("ip failed: " << run.err);
    return run.status.success();
  }

private:
  void link(const std::string& host, const std::string& port, const std::string& address) {
    REQUIRE(ip({"link", "add", "name", "eth0", "netns", host, "type", "veth", "peer", "name", port, "netns", coupler}));
    REQUIRE(ip({"-n", coupler, "link", "set", port, "master", "br0", "up"}));
    REQUIRE(ip({"-n", host, "addr", "add", address, "dev", "eth0"}));
    REQUIRE(ip({"-n", host, "link", "set", "eth0", "up"}));
  }

  /// Namespaces a crashed earlier run left: ours by prefix, whose pid no longer runs.
  static void removeStale() {
    if (::access("/usr/sbin/ip", X_OK) != 0) return;
    auto list = runToEnd("/usr/sbin/ip", {"netns", "list"}, {}, 20);
    std::istringstream lines(list.out);
    for (std::string name, rest; lines >> name && std::getline(lines, rest);) {
      if (name.rfind(prefix, 0) != 0) continue;
      const std::string pid = name.substr(std::string(prefix).size(), name.rfind('-') - std::string(prefix).size());
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (::kill(std::stoi(pid), 0) != 0 && errno == ESRCH) ip({"netns", "del", name});
    }
  }

  /// Removes what it holds however the test ends, including a REQUIRE failing halfway through
  /// the constructor (a member, so it is destroyed then too).
  struct Made {
    std::vector<std::string> names;
    ~Made() {
      for (const auto& name : names) ip({"netns", "del", name});
    }
  } made_;
};

} // namespace systole::test
