#pragma once
// The transport an integration test runs over. ctest registers the transport-independent cases
// ([transport]) three times: as integration/<case> over TCP, and as integration/unix/<case> and
// integration/mpi-port/<case> with SYSTOLE_TEST_TRANSPORT=unix or mpi-port, where every scene a
// test uses is rewritten to listen that way (coupler.listen: unix or mpi-port).
#include "tests/integration/support/Processes.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace systole::test {

/// "tcp" (the default), "unix" or "mpi-port".
inline std::string testTransport() {
  const char* t = std::getenv("SYSTOLE_TEST_TRANSPORT");
  return t && *t ? t : "tcp";
}
inline bool overMpiPort() { return testTransport() == "mpi-port"; }

/// Appended to a test's directory name, so the variants of one case may run at the same time.
inline std::string transportSuffix() { return testTransport() == "tcp" ? "" : "-" + testTransport(); }

/// Scene text with `coupler.listen` set to the test transport (unchanged over TCP). MPI reports
/// no dead peer (no end of stream as on sockets): the heartbeat watchdog is what notices a crash,
/// so over mpi-port a scene without its own peer-timeout gets a short one (3 s, heartbeat 0.5 s)
/// to keep the failure tests' time bounds.
inline std::string withTestTransport(std::string text) {
  if (testTransport() == "tcp") return text;
  const bool ownTimeout = text.find("peer-timeout") != std::string::npos;
  const std::string keys = "listen: " + testTransport() +
                           (overMpiPort() && !ownTimeout ? ", peer-timeout: 3, heartbeat: 0.5" : "");
  const auto at = text.find("\ncoupler: {");
  if (at != std::string::npos) {
    text.insert(at + 11, keys + ", ");
  } else {
    const auto participants = text.find("\nparticipants:");
    REQUIRE(participants != std::string::npos);
    text.insert(participants + 1, "coupler: {" + keys + "}\n");
  }
  return text;
}

/// The scene file a test should use: `path` itself over TCP; else a rewritten copy in `dir` (the
/// test's own directory).
inline std::string sceneFor(const std::string& path, const std::string& dir) {
  if (testTransport() == "tcp") return path;
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string copy = dir + "/" + testTransport() + "-" + std::filesystem::path(path).filename().string();
  std::ofstream(copy) << withTestTransport(text.str());
  return copy;
}

} // namespace systole::test
