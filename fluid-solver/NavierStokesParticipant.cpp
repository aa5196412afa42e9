#include "fluid-solver/NavierStokesParticipant.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"
#include "fluid-solver/ns/FluidRunLoops.hpp"
#include "systole/Participant.hpp"

#include <cstdint>
#include <filesystem>
#include <type_traits>

namespace systole::fluid {

// ns::runCoupled passes vertex ids as std::int32_t.
static_assert(std::is_same_v<VertexID, std::int32_t>);

namespace {
// The mesh file must exist before gmsh is asked (it only logs a missing file), and --check says so.
void requireMeshFile(const SceneParticipant& entry, const ns::FluidSceneSettings& settings) {
  if (!settings.meshPath.empty() && !std::filesystem::is_regular_file(settings.meshPath))
    entry.settings.child("mesh").error("no file " + settings.meshPath +
                                       " (a relative path is taken from the scene file's directory)");
}
} // namespace

void runNavierStokesStandalone(const std::string& scenePath, const SceneParticipant& entry,
                               const yaml::Settings& scene) {
  const auto settings = ns::FluidSceneSettings::read(entry.settings, entry.model, scenePath);
  requireMeshFile(entry, settings);
  const double end = scene.child("time").requiredNumber("end", yaml::Range::positive());
  scene.errors().throwIfAny();
  ns::FluidRunner runner(settings);
  ns::runStandalone(runner, end);
}

void runNavierStokesCoupled(const std::string& scenePath, const std::string& name,
                            const SceneParticipant& entry, const yaml::Settings& scene, bool check) {
  (void)scene;
  const auto settings = ns::FluidSceneSettings::read(entry.settings, entry.model, scenePath);
  requireMeshFile(entry, settings);
  if (settings.interfaceGroup.empty())
    entry.settings.error("a coupled navier-stokes participant needs interface: {group: NAME}");
  entry.settings.errors().throwIfAny();
  if (check) return;
  // Each rank would register the whole interface with the coupler: not supported yet.
  if (fem::worldSize() > 1)
    throw ConfigError(scenePath + ": participant '" + name + "' (navier-stokes) runs coupled on one "
                      "rank only; remove its 'ranks:' setting (several ranks work with --standalone)");
  ns::FluidRunner runner(settings);
  Participant participant(name, scenePath);
  ns::runCoupled(participant, runner, entry.mesh);
}

} // namespace systole::fluid
