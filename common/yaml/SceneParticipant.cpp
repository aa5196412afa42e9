#include "SceneParticipant.hpp"

#include <sstream>

namespace systole {

SceneParticipant findSceneParticipant(const yaml::Settings& scene, const std::string& name) {
  const yaml::Settings participants = scene.child("participants");
  const std::vector<std::string> names =
      participants.isMap() ? participants.keys() : std::vector<std::string>{};
  bool found = false;
  for (const auto& candidate : names) found = found || candidate == name;
  if (!found) {
    std::ostringstream message;
    message << scene.file() << ":" << participants.line() << ": participants: no participant '"
            << name << "'";
    if (names.empty()) {
      message << "; the scene declares none";
    } else {
      message << "; the scene has:";
      for (const auto& candidate : names) message << " " << candidate;
      const std::string guess = yaml::nearest(name, names);
      if (!guess.empty()) message << " (did you mean '" << guess << "'?)";
    }
    throw ConfigError(message.str());
  }

  const yaml::Settings entry = participants.child(name);
  SceneParticipant result{entry, entry.requiredString("model"), "", entry.child("settings")};
  const yaml::Settings mesh = entry.child("mesh");
  const yaml::Settings meshes = entry.child("meshes");
  if (mesh.present()) {
    result.mesh = mesh.string("");
  } else if (meshes.present()) {
    const std::vector<std::string> list = meshes.strings();
    if (list.size() == 1) {
      result.mesh = list.front();
    } else {
      meshes.error("this solver provides exactly one mesh; list one name");
    }
  } else {
    entry.error("missing key 'mesh': name the mesh this participant provides");
  }
  return result;
}

bool requireModel(const SceneParticipant& participant, std::string_view expected,
                  std::string_view solver) {
  // A missing model is already recorded; the settings can still be checked against `expected`.
  if (participant.model.empty() || participant.model == expected) return true;
  std::ostringstream message;
  message << "model '" << participant.model << "' is not provided by " << solver << " (it provides "
          << expected << "); change the model or the solver";
  participant.entry.child("model").error(message.str());
  return false;
}

} // namespace systole
