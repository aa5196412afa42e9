#pragma once
// The rendezvous two separately started MPI jobs need to connect through a port. Open MPI 4 only
// lets MPI_Comm_connect find an MPI_Open_port of another job when both jobs know one PMIx server:
// `ompi-server --report-uri FILE` started once, and every process given
// OMPI_MCA_pmix_server_uri=file:FILE (singletons) or `mpirun --ompi-server file:FILE` (jobs).
// Without it MPI_Comm_accept waits forever. The coupler starts it in the run directory, so a
// participant finds it next to the coupler's address file.
#include <string>
#include <sys/types.h>

namespace systole::transport {

class OmpiServer {
public:
  /// Starts ompi-server writing its URI to `uriPath` and waits (up to `timeout` s) for it. It dies
  /// with this process (PR_SET_PDEATHSIG), so a killed coupler leaves no server behind.
  OmpiServer(const std::string& uriPath, const std::string& logPath, double timeout);
  ~OmpiServer();
  OmpiServer(const OmpiServer&) = delete;
  OmpiServer& operator=(const OmpiServer&) = delete;

private:
  pid_t pid_ = -1;
  std::string uriPath_;
};

/// Before MPI_Init of a process that connects through ports: points OMPI_MCA_pmix_server_uri at
/// `uriPath` unless the user already set it (an ompi-server of their own, e.g. across hosts).
void useOmpiServer(const std::string& uriPath);

} // namespace systole::transport
