// A participant for the three-participant test: on 5 vertices at x = 0..4 it "solves"
//     out(x) = gain * in(x) + offset + x + t
// for the scalar it writes, given the scalar it reads. Three of them in a ring (A -> B -> C -> A)
// have a closed-form fixed point (tests/integration/ThreeParticipantsTest.cpp); with
// |gain_A gain_B gain_C| > 1 plain iteration diverges, so the coupling must accelerate.
//
//   systole-test-ring-dummy --scene FILE --participant NAME [--check]
// Settings (participants.NAME.settings): reads, writes (data names), gain, offset.
#include "systole/Participant.hpp"
#include "common/GuardedMain.hpp"
#include "common/ParticipantArguments.hpp"
#include "common/Log.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <string>
#include <vector>

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const auto args = systole::parseParticipantArguments(argc, argv, "systole-test-ring-dummy");
    const std::string &scene = args.scene, &name = args.participant;
    const bool check = args.check;
    const auto document = systole::yaml::Settings::loadFile(scene);
    const auto entry = systole::findSceneParticipant(document, name);
    systole::requireModel(entry, "ring", "systole-test-ring-dummy");
    const std::string reads = entry.settings.requiredString("reads");
    const std::string writes = entry.settings.requiredString("writes");
    const double gain = entry.settings.number("gain", 1.0);
    const double offset = entry.settings.number("offset", 0.0);
    entry.settings.finish();
    document.errors().throwIfAny();
    if (check) return 0;

    systole::Participant p(name, scene);
    const int n = 5;
    std::vector<double> coords;
    for (int i = 0; i < n; ++i) coords.insert(coords.end(), {double(i), 0.0, 0.0});
    std::vector<systole::VertexID> ids(n);
    p.setMeshVertices(entry.mesh, coords, ids);
    std::vector<double> in(n, 0.0), out(n, 0.0);
    if (p.requiresInitialData()) p.writeData(entry.mesh, writes, ids, out);
    p.initialize();
    double t = 0.0;
    long windows = 0;
    while (p.isCouplingOngoing()) {
      (void)p.requiresWritingCheckpoint(); // no state: t is advanced only when a window ends
      const double dt = p.getMaxTimeStepSize();
      p.readData(entry.mesh, reads, ids, dt, in);
      for (int i = 0; i < n; ++i) out[i] = gain * in[i] + offset + coords[3 * i] + (t + dt);
      p.writeData(entry.mesh, writes, ids, out);
      p.advance(dt);
      if (p.requiresReadingCheckpoint()) continue;
      t += dt;
      ++windows;
    }
    p.finalize();
    systole::log::info(name, ": finished ", windows, " windows");
    return 0;
  });
}
