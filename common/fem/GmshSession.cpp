#include "common/fem/GmshSession.hpp"

#include "common/Error.hpp"

#include <gmsh.h>

#include <cstdlib>
#include <mutex>

namespace systole::fem {
namespace {

void startGmsh() {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
}

void stopGmsh() { gmsh::finalize(); }

} // namespace

void ensureGmsh() {
  static std::once_flag once;
  std::call_once(once, [] {
    startGmsh();
    std::atexit(stopGmsh);
  });
}

void restartGmsh() {
  ensureGmsh();
  stopGmsh();
  startGmsh();
}

namespace detail {
void gmshFailed(const std::string& what, const std::string& message) {
  restartGmsh();
  throw ConfigError(what + ": " + message);
}
} // namespace detail

} // namespace systole::fem
