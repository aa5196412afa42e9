#include "RunTokenSource.hpp"

#include "../Error.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace systole::transport {

std::string runTokenFromEnvironment() {
  if (const char* token = std::getenv("SYSTOLE_TOKEN"); token && *token) return token;
  const char* path = std::getenv("SYSTOLE_TOKEN_FILE");
  if (!path || !*path) return {};
  struct stat info {};
  if (::stat(path, &info) != 0)
    throw PeerError(std::string("cannot read the run token file ") + path + " ($SYSTOLE_TOKEN_FILE): " +
                    std::strerror(errno) + "; the run directory must be shared with this host");
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0)
    throw PeerError(std::string("the run token file ") + path + " ($SYSTOLE_TOKEN_FILE) is open to " +
                    "other users; `chmod 600` it (systole run writes it so)");
  std::ifstream in(path);
  std::string token;
  if (!(in >> token))
    throw PeerError(std::string("the run token file ") + path + " ($SYSTOLE_TOKEN_FILE) is empty " +
                    "or unreadable");
  return token;
}

} // namespace systole::transport
