#pragma once
// gmsh is one library state per process (a model, options, a log): this is the one place that
// starts and stops it. Everything that meshes or reads meshes calls ensureGmsh() first.
// Two gmsh 4.8 pitfalls live here too: its API throws std::string (not std::exception), and after
// a failed mesh generation the library is unusable until finalize() + initialize().
#include <exception>
#include <string>

namespace systole::fem {

/// Starts gmsh on first call, with a quiet terminal (further calls do nothing); gmsh is finalized
/// at process exit.
void ensureGmsh();

/// Stops and starts gmsh again: an empty model and every option back at its default. For a
/// failed generate() and for meshes that must not inherit options an earlier mesh set.
void restartGmsh();

namespace detail {
/// Restarts gmsh and throws ConfigError "<what>: <message>".
[[noreturn]] void gmshFailed(const std::string& what, const std::string& message);
} // namespace detail

/// Runs `step` (gmsh calls); when gmsh fails (throws std::string or std::exception) restarts gmsh
/// and throws ConfigError "<what>: <gmsh's message>".
template <class Step> void runGmsh(const std::string& what, Step&& step) {
  try {
    step();
  } catch (const std::string& message) { // gmsh 4.8 throws std::string
    detail::gmshFailed(what, message);
  } catch (const std::exception& e) {
    detail::gmshFailed(what, e.what());
  }
}

} // namespace systole::fem
