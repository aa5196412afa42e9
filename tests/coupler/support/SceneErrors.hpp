#pragma once
// The ConfigError a scene text raises, for the scene-loader tests.
#include "coupler/config/SceneLoader.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace systole::test {

/// Every message of the ConfigError `text` raises (loaded as `file`), one per line; fails when
/// the scene loads.
inline std::vector<std::string> sceneErrors(const std::string& text, const std::string& file) {
  try {
    config::loadSceneFromString(text, file);
  } catch (const ConfigError& e) {
    std::vector<std::string> lines;
    std::istringstream in(e.what());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  FAIL("the scene loaded without error");
  return {};
}

/// The only message; fails when there is not exactly one.
inline std::string onlySceneError(const std::string& text, const std::string& file) {
  const auto errors = sceneErrors(text, file);
  for (const auto& e : errors) UNSCOPED_INFO(e);
  REQUIRE(errors.size() == 1);
  return errors.front();
}

} // namespace systole::test
