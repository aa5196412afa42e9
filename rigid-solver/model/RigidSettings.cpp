#include "RigidSettings.hpp"

#include "SettingsValues.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <set>

namespace systole::rigid {

RigidSettings RigidSettings::read(const yaml::Settings& node) {
  RigidSettings result;
  result.model.gravity = readVector(node.child("gravity"), Vector3::Zero());
  const std::string load = node.child("load-data").choice({"Pressure", "Traction"}, "Pressure");
  result.model.coupledLoad = load == "Traction" ? CoupledLoad::Traction : CoupledLoad::Pressure;
  result.outputEvery = node.integer("output-every", 1, yaml::Range::atLeast(1));
  const yaml::Settings bodies = node.required("bodies");
  std::set<std::string> names;
  for (const yaml::Settings& element : bodies.elements()) {
    BodyDefinition body = readBody(element);
    if (!body.name.empty() && !names.insert(body.name).second)
      element.child("name").error("body '" + body.name + "' is defined twice; names must be unique");
    result.model.bodies.push_back(std::move(body));
  }
  if (bodies.isSequence() && result.model.bodies.empty())
    bodies.error("must list at least one body");
  node.finish();
  return result;
}

RigidSettings RigidSettings::fromScene(const yaml::Settings& scene, const std::string& participant) {
  const SceneParticipant entry = findSceneParticipant(scene, participant);
  RigidSettings result;
  if (requireModel(entry, "rigid-6dof", "systole-rigid")) {
    if (entry.settings.present()) {
      result = read(entry.settings);
    } else {
      entry.entry.error("missing key 'settings' (rigid-6dof needs at least its bodies:)");
    }
  }
  scene.errors().throwIfAny();
  return result;
}

RigidSettings RigidSettings::fromScene(const std::string& scenePath, const std::string& participant) {
  return fromScene(yaml::Settings::loadFile(scenePath), participant);
}

} // namespace systole::rigid
