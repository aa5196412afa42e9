// A "fluid" for testing systole-solid coupled: writes a prescribed, uniform Pressure on a few
// vertices (a consistent mapping carries a constant to every vertex of the solid's interface
// exactly) and reads the Displacement back, so the coupled solid must reproduce its standalone run
// under the same pressure. Stateless: checkpoints are consumed and ignored.
//
//   systole-test-pressure-writer --scene FILE --participant NAME [--check]
//
// Model `uniform-pressure`, settings: {pressure: P [Pa], points: [[x, y, z], ...]}.
#include "common/Error.hpp"
#include "common/GuardedMain.hpp"
#include "common/ParticipantArguments.hpp"
#include "common/Log.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "systole/Participant.hpp"

#include <string>
#include <vector>

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const auto args = systole::parseParticipantArguments(argc, argv, "systole-test-pressure-writer");
    const std::string &scenePath = args.scene, &name = args.participant;
    const bool check = args.check;
    systole::log::setTag(name + ":0");
    const auto scene = systole::yaml::Settings::loadFile(scenePath);
    const auto entry = systole::findSceneParticipant(scene, name);
    systole::requireModel(entry, "uniform-pressure", "systole-test-pressure-writer");
    const double p = entry.settings.requiredNumber("pressure");
    std::vector<double> coordinates;
    for (const auto& point : entry.settings.child("points").elements()) {
      const std::vector<double> x = point.numbers();
      if (x.size() != 3) point.error("give 3 coordinates [m]");
      coordinates.insert(coordinates.end(), x.begin(), x.end());
    }
    if (coordinates.empty()) entry.settings.child("points").error("give at least one point");
    entry.settings.finish();
    scene.errors().throwIfAny();
    if (check) return 0;

    const std::size_t n = coordinates.size() / 3;
    systole::Participant participant(name, scenePath);
    std::vector<systole::VertexID> ids(n);
    participant.setMeshVertices(entry.mesh, coordinates, ids);
    const std::vector<double> pressure(n, p);
    if (participant.requiresInitialData()) participant.writeData(entry.mesh, "Pressure", ids, pressure);
    participant.initialize();
    std::vector<double> displacement(3 * n, 0.0);
    while (participant.isCouplingOngoing()) {
      (void)participant.requiresWritingCheckpoint();
      const double dt = participant.getMaxTimeStepSize();
      participant.readData(entry.mesh, "Displacement", ids, dt, displacement);
      participant.writeData(entry.mesh, "Pressure", ids, pressure);
      participant.advance(dt);
      (void)participant.requiresReadingCheckpoint();
    }
    participant.finalize();
    return 0;
  });
}
