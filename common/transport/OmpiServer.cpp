#include "OmpiServer.hpp"

#include "../Error.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace systole::transport {

OmpiServer::OmpiServer(const std::string& uriPath, const std::string& logPath, double timeout)
    : uriPath_(uriPath) {
  std::error_code ignored;
  std::filesystem::remove(uriPath, ignored);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw Error("cannot start ompi-server: fork failed");
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(1);
    // Its output goes to a log, never to the coupler's pipes (the launcher waits for those).
    const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (log >= 0) {
      ::dup2(log, 1);
      ::dup2(log, 2);
    }
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    ::setpgid(0, 0); // not in the coupler's group: a Ctrl-C there must not reach it first
    ::execlp("ompi-server", "ompi-server", "--no-daemonize", "-r", uriPath.c_str(), nullptr);
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(uriPath);
    std::string uri;
    if (std::getline(in, uri) && !uri.empty()) return;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw Error("ompi-server exited before reporting its URI (see " + logPath +
                  "); is Open MPI installed (ompi-server on PATH)?");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw Error("ompi-server did not write " + uriPath + " within " +
              std::to_string(static_cast<int>(timeout)) + " s (see " + logPath + ")");
}

OmpiServer::~OmpiServer() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  for (int i = 0; i < 100; ++i) {
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  std::error_code ignored;
  std::filesystem::remove(uriPath_, ignored);
}

void useOmpiServer(const std::string& uriPath) {
  const char* set = std::getenv("OMPI_MCA_pmix_server_uri");
  if (set && *set) return;
  ::setenv("OMPI_MCA_pmix_server_uri", ("file:" + uriPath).c_str(), 1);
}

} // namespace systole::transport
