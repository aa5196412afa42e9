// A "fluid" for testing systole-rigid: the pressure on a hinged plate as a known function of the
// plate's angle, so the coupled equilibrium is known in closed form.
//
//   systole-rigid-pressure-dummy --scene FILE --participant NAME [--check]
//
// Model `angle-pressure`, settings (participants.NAME.settings):
//   rigid: Rigid        # the rigid participant; its first body with a shape must be hinged
//   pressure: 10        # P0 [Pa]
//   zero-angle: 1       # φ1 [rad]: the pressure difference P(φ) = P0 (1 - φ/φ1) vanishes there
// Its mesh has the vertices of the rigid surface (so the nearest-neighbour mapping is one to one).
// Each iteration it reads the Displacement, infers the hinge angle φ from the vertex farthest from
// the axis, and writes a pressure linear across the plate's thickness: P(φ) on the face facing -n,
// 0 on the face facing +n (n the thinnest box direction, carried with the plate). By the divergence
// theorem that load is a moment P(φ) A (c - r)×n about the hinge point r (A the face area, c the box
// centre), so with a torsion spring k the coupled equilibrium is k φ = P(φ) A ((c - r)×n)·a.
#include "common/Error.hpp"
#include "common/GuardedMain.hpp"
#include "common/ParticipantArguments.hpp"
#include "common/Log.hpp"
#include "rigid-solver/model/RigidSettings.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "systole/Participant.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using systole::rigid::Vector3;

namespace {

struct Plate {
  Vector3 point, axis, centre, normal;
  double thickness = 0.0;
};

Plate plateOf(const systole::rigid::RigidSettings& rigid, const std::string& scene) {
  for (const auto& body : rigid.model.bodies) {
    if (!body.shape) continue;
    if (body.joint.type != systole::rigid::JointType::Hinge)
      throw systole::ConfigError(scene + ": the pressure dummy needs a hinged body, '" + body.name +
                                 "' is not");
    Plate plate{body.joint.point, body.joint.axis, body.shape->centre, Vector3::Zero(), 0.0};
    int thin = 0;
    body.shape->size.minCoeff(&thin);
    plate.normal = Vector3::Unit(thin);
    plate.thickness = body.shape->size[thin];
    return plate;
  }
  throw systole::ConfigError(scene + ": the rigid participant has no body with a shape");
}

// Signed angle about the axis that turns (x0 - r) into (x - r), both projected on the plane ⊥ axis.
double hingeAngle(const Plate& plate, const Vector3& x0, const Vector3& x) {
  auto perpendicular = [&](const Vector3& v) { return Vector3(v - v.dot(plate.axis) * plate.axis); };
  const Vector3 a = perpendicular(x0 - plate.point), b = perpendicular(x - plate.point);
  return std::atan2(plate.axis.dot(a.cross(b)), a.dot(b));
}

} // namespace

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const auto args = systole::parseParticipantArguments(argc, argv, "systole-rigid-pressure-dummy");
    const std::string &scenePath = args.scene, &name = args.participant;
    const bool check = args.check;
    systole::log::setTag(name + ":0");
    const auto scene = systole::yaml::Settings::loadFile(scenePath);
    const auto entry = systole::findSceneParticipant(scene, name);
    systole::requireModel(entry, "angle-pressure", "systole-rigid-pressure-dummy");
    const std::string rigidName = entry.settings.requiredString("rigid");
    const double p0 = entry.settings.number("pressure", 10.0);
    const double zeroAngle = entry.settings.number("zero-angle", 1.0, systole::yaml::Range::positive());
    entry.settings.finish();
    scene.errors().throwIfAny();
    // The rigid participant's settings are its own to report (systole check runs it too).
    if (check) return 0;
    const auto rigid = systole::rigid::RigidSettings::fromScene(scene, rigidName);
    const Plate plate = plateOf(rigid, scenePath);

    systole::rigid::RigidSystem geometry(rigid.model); // only for the surface's initial coordinates
    const std::vector<double> coordinates = geometry.initialCoordinates();
    const std::size_t n = coordinates.size() / 3;
    std::vector<Vector3> x0(n);
    for (std::size_t i = 0; i < n; ++i) x0[i] = Vector3(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
    std::size_t far = 0;
    for (std::size_t i = 0; i < n; ++i)
      if ((x0[i] - plate.point).cross(plate.axis).norm() > (x0[far] - plate.point).cross(plate.axis).norm()) far = i;

    systole::Participant participant(name, scenePath);
    std::vector<systole::VertexID> ids(n);
    participant.setMeshVertices(entry.mesh, coordinates, ids);
    participant.initialize();
    std::vector<double> displacement(3 * n, 0.0), pressure(n, 0.0);
    double angle = 0.0;
    while (participant.isCouplingOngoing()) {
      (void)participant.requiresWritingCheckpoint(); // no state: the pressure is a function of φ
      const double dt = participant.getMaxTimeStepSize();
      participant.readData(entry.mesh, "Displacement", ids, dt, displacement);
      const Vector3 moved = x0[far] + Vector3(displacement[3 * far], displacement[3 * far + 1], displacement[3 * far + 2]);
      angle = hingeAngle(plate, x0[far], moved);
      const double difference = p0 * (1.0 - angle / zeroAngle);
      // The vertices are the initial ones (rotated by the initial angle, zero in our scenes), so
      // the thickness coordinate is taken in the initial configuration: the field moves with the plate.
      for (std::size_t i = 0; i < n; ++i)
        pressure[i] = difference * (0.5 - (x0[i] - plate.centre).dot(plate.normal) / plate.thickness);
      participant.writeData(entry.mesh, "Pressure", ids, pressure);
      participant.advance(dt);
      (void)participant.requiresReadingCheckpoint();
    }
    participant.finalize();
    systole::log::info("final plate angle ", angle, " rad");
    return 0;
  });
}
