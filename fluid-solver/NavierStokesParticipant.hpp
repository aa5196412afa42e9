#pragma once
// The navier-stokes and stokes models of systole-fluid: a coupled run through the adapter
// (Displacement read on the interface vertices, Pressure, Traction or Force written, the full
// flow and mesh state checkpointed for implicit schemes) and the standalone run with prescribed
// wall motion. Both loops are fluid-solver/ns/FluidRunLoops.hpp; this file reads the scene.
#include "common/yaml/SceneParticipant.hpp"

#include <string>

namespace systole::fluid {

/// Coupled run of participant `name`. Throws ConfigError / Error.
void runNavierStokesCoupled(const std::string& scenePath, const std::string& name,
                            const SceneParticipant& entry, const yaml::Settings& scene, bool check);

/// Standalone run to the scene's time.end; fields and watch points per the settings' output.
void runNavierStokesStandalone(const std::string& scenePath, const SceneParticipant& entry,
                               const yaml::Settings& scene);

} // namespace systole::fluid
