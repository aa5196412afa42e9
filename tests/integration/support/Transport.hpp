#pragma once
// The transport an integration test runs over. ctest registers the transport-independent cases
// ([transport]) twice: as integration/<case> over TCP, and as integration/mpi-port/<case> with
// SYSTOLE_TEST_TRANSPORT=mpi-port, where every scene a test uses is rewritten to listen on an MPI
// port (coupler.listen: mpi-port).
#include "Processes.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace systole::test {

inline bool overMpiPort() {
  const char* t = std::getenv("SYSTOLE_TEST_TRANSPORT");
  return t && std::string(t) == "mpi-port";
}

/// Scene text with `coupler.listen` set to mpi-port. MPI reports no dead peer (no end of stream
/// as on TCP): the heartbeat watchdog is what notices a crash, so a scene without its own
/// peer-timeout gets a short one (3 s, heartbeat 0.5 s) to keep the failure tests' time bounds.
inline std::string withMpiPort(std::string text) {
  const bool ownTimeout = text.find("peer-timeout") != std::string::npos;
  const std::string keys = ownTimeout ? "listen: mpi-port" : "listen: mpi-port, peer-timeout: 3, heartbeat: 0.5";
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

/// The scene file a test should use: `path` itself over TCP; over mpi-port a rewritten copy in
/// `dir` (the test's own directory).
inline std::string sceneFor(const std::string& path, const std::string& dir) {
  if (!overMpiPort()) return path;
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string copy = dir + "/mpi-port-" + std::filesystem::path(path).filename().string();
  std::ofstream(copy) << withMpiPort(text.str());
  return copy;
}

} // namespace systole::test
