// A "solid" for tests/integration/FluidCoupledTest.cpp: on `vertices` points evenly spaced from
// (x0, y, 0) to (x1, y, 0) it writes the prescribed Displacement (0, A sin(2π t / T), 0) at each
// window end — the same law as systole-fluid's 2D `wall-motion` setting, uniform in space so that
// any consistent mapping carries it exactly — and records the Pressure it reads, once per
// completed window, as rows "t,p_0,...,p_{n-1}" in the CSV `record`.
//
//   systole-test-wall-dummy --scene FILE --participant NAME [--check]
// Settings (participants.NAME.settings): amplitude, period, x0, x1, y, vertices, record.
#include "systole/Participant.hpp"
#include "common/GuardedMain.hpp"
#include "common/ParticipantArguments.hpp"
#include "common/Log.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const auto args = systole::parseParticipantArguments(argc, argv, "systole-test-wall-dummy");
    const std::string &scene = args.scene, &name = args.participant;
    const bool check = args.check;
    const auto document = systole::yaml::Settings::loadFile(scene);
    const auto entry = systole::findSceneParticipant(document, name);
    systole::requireModel(entry, "prescribed-wall", "systole-test-wall-dummy");
    const double amplitude = entry.settings.requiredNumber("amplitude");
    const double period = entry.settings.requiredNumber("period");
    const double x0 = entry.settings.requiredNumber("x0"), x1 = entry.settings.requiredNumber("x1");
    const double y = entry.settings.requiredNumber("y");
    const int n = static_cast<int>(entry.settings.integer("vertices", 11));
    const std::string record = entry.settings.requiredString("record");
    entry.settings.finish();
    document.errors().throwIfAny();
    if (check) return 0;

    systole::Participant p(name, scene);
    std::vector<double> coords;
    for (int i = 0; i < n; ++i) coords.insert(coords.end(), {x0 + (x1 - x0) * i / (n - 1), y, 0.0});
    std::vector<systole::VertexID> ids(n);
    p.setMeshVertices(entry.mesh, coords, ids);
    std::vector<double> pressure(n, 0.0), displacement(3 * n, 0.0);
    if (p.requiresInitialData()) p.writeData(entry.mesh, "Displacement", ids, displacement);
    p.initialize();
    std::ofstream out(record);
    out << std::setprecision(17);
    double t = 0.0;
    int repeated = 0;
    while (p.isCouplingOngoing()) {
      (void)p.requiresWritingCheckpoint(); // the state is t, advanced only when a window ends
      const double dt = p.getMaxTimeStepSize();
      p.readData(entry.mesh, "Pressure", ids, dt, pressure);
      const double s = amplitude * std::sin(2.0 * M_PI * (t + dt) / period);
      for (int i = 0; i < n; ++i) displacement[3 * i + 1] = s;
      p.writeData(entry.mesh, "Displacement", ids, displacement);
      p.advance(dt);
      if (p.requiresReadingCheckpoint()) {
        ++repeated;
        continue;
      }
      t += dt;
      out << t;
      for (double value : pressure) out << ',' << value;
      out << '\n' << std::flush;
    }
    p.finalize();
    systole::log::info(name, ": ", repeated, " window iterations repeated");
    return 0;
  });
}
