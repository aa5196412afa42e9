#pragma once
// The exit-code contract of every Systole executable: 0 success, 1 run-time error (systole::Error,
// a peer or data problem), 2 configuration error (systole::ConfigError: fix the scene and rerun).
// Each error reaches stderr as log lines, one per line of its message (a ConfigError may list
// several problems of one scene).
#include "common/Error.hpp"
#include "common/Log.hpp"

#include <exception>
#include <sstream>
#include <string>

namespace systole {

inline void logErrorLines(const std::string& message, const char* prefix = "") {
  std::istringstream lines(message);
  for (std::string line; std::getline(lines, line);) log::error(prefix, line);
}

/// Runs `body` (returning the exit code) and turns what it throws into the contract's codes.
template <typename Body> int guardedMain(Body&& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    logErrorLines(e.what());
    return 2;
  } catch (const Error& e) {
    logErrorLines(e.what());
    return 1;
  } catch (const std::exception& e) { // a bug, not a user error: still leave with a message
    logErrorLines(e.what(), "internal error: ");
    return 1;
  } catch (const std::string& e) { // gmsh throws std::string
    logErrorLines(e, "gmsh: ");
    return 1;
  }
}

} // namespace systole
