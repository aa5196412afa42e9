#pragma once
// What a solver reads of its participant entry in a scene: the model name, its one mesh and the
// `settings:` mapping. The coupler validates the rest of the entry (solver, args, ...); a solver
// checks only what it owns, so it never calls finish() on the participant mapping itself.
// Shared by every solver executable.
#include "common/yaml/Settings.hpp"

#include <string>
#include <string_view>

namespace systole {

struct SceneParticipant {
  yaml::Settings entry;    ///< participants.<name>
  std::string model;       ///< participants.<name>.model ("" and an error when missing)
  std::string mesh;        ///< participants.<name>.mesh, or the only entry of `meshes:`
  yaml::Settings settings; ///< participants.<name>.settings (may be absent: all defaults)
};

/// Finds participants.<name> in a loaded scene. Throws ConfigError right away when the scene has no
/// such participant (nothing else can be checked then); other problems (missing model, not exactly
/// one mesh) are recorded in the document's error list for the caller to throw with the rest.
SceneParticipant findSceneParticipant(const yaml::Settings& scene, const std::string& name);

/// Records an error on participants.<name>.model unless it is `expected`; `solver` names the
/// executable in the message. Returns false for another model: its settings follow another schema,
/// so reading them would only add noise to the one real error.
bool requireModel(const SceneParticipant& participant, std::string_view expected,
                  std::string_view solver);

/// The `settings:` of participants.<name> as `read` gives them (a reader that records its errors
/// in the document, e.g. a settings type's static read), or defaults when the model is not
/// `model` (requireModel's error). Throws ConfigError with every problem found, one per line.
template <class Reader>
auto readModelSettings(const yaml::Settings& scene, const std::string& name, std::string_view model,
                       std::string_view solver, Reader read) -> decltype(read(scene)) {
  const SceneParticipant entry = findSceneParticipant(scene, name);
  decltype(read(scene)) result{};
  if (requireModel(entry, model, solver)) result = read(entry.settings);
  scene.errors().throwIfAny();
  return result;
}

} // namespace systole
