#include "Trajectory.hpp"

#include "common/Error.hpp"

#include <cstdio>
#include <filesystem>

namespace systole::rigid {

TrajectoryWriter::TrajectoryWriter(const std::string& directory, const RigidSystem& system) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw Error("cannot create output directory '" + directory + "': " + ec.message());
  for (const RigidBody& body : system.bodies()) {
    const std::string path =
        (std::filesystem::path(directory) / ("trajectory-" + body.definition().name + ".csv")).string();
    auto file = std::make_unique<std::ofstream>(path);
    if (!*file) throw Error("cannot write trajectory file '" + path + "'");
    *file << "time,x,y,z,qw,qx,qy,qz,omega_x,omega_y,omega_z,angle,kinetic,potential,Lx,Ly,Lz\n";
    paths_.push_back(path);
    files_.push_back(std::move(file));
  }
}

void TrajectoryWriter::write(const RigidSystem& system) {
  const Vector3 g = system.model().gravity;
  for (std::size_t b = 0; b < files_.size(); ++b) {
    const RigidBody& body = system.bodies()[b];
    const Vector3 x = body.position(), w = body.angularVelocity(), l = body.angularMomentum();
    const Quaternion q = body.quaternion();
    const double values[] = {body.state().time, x.x(), x.y(), x.z(), q.w(), q.x(), q.y(), q.z(),
                             w.x(), w.y(), w.z(), body.angle(), body.kineticEnergy(),
                             body.potentialEnergy(g), l.x(), l.y(), l.z()};
    std::string row;
    char cell[32];
    for (double v : values) {
      std::snprintf(cell, sizeof cell, "%.17g", v);
      if (!row.empty()) row += ',';
      row += cell;
    }
    *files_[b] << row << '\n';
    // Flushed per row: a coupled run that dies mid-way still leaves a readable trajectory.
    files_[b]->flush();
  }
}

} // namespace systole::rigid
