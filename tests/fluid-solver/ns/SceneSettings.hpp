#pragma once
// A participant's `settings:` block as a scene would give it, read by the real scene reader
// (FluidSceneSettings::read), for tests that run a FluidRunner on a mesh built in memory.
#include "common/yaml/Settings.hpp"
#include "fluid-solver/ns/FluidSceneSettings.hpp"

#include <string>

namespace systole::fluid::ns::test {

/// `body`: the keys under settings:, each line indented by two spaces. `mesh:` is supplied (the
/// runner is given its mesh directly).
inline FluidSceneSettings readSettings(const std::string& body) {
  const std::string text = "settings:\n  mesh: unused.msh\n" + body;
  const auto scene = yaml::Settings::loadString(text, "scene.yaml");
  return FluidSceneSettings::read(scene.child("settings"), "navier-stokes", "scene.yaml");
}

} // namespace systole::fluid::ns::test
