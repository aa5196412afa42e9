#pragma once
// Trajectory output: one CSV per body, <output dir>/trajectory-<body>.csv, one row per written
// step with the columns
//   time                       [s]
//   x, y, z                    reference point (centre of mass, pivot or hinge point) [m]
//   qw, qx, qy, qz             orientation Λ as a unit quaternion (body axes -> global axes)
//   omega_x, omega_y, omega_z  angular velocity, global axes [rad/s]
//   angle                      hinge angle (hinged bodies) or rotation angle |log Λ| [rad]
//   kinetic, potential         energies [J] (potential: gravity and springs)
//   Lx, Ly, Lz                 angular momentum about the reference point, global axes [kg m²/s]
// Numbers are written with 17 significant digits, so a reader gets the doubles back exactly.
#include "RigidSystem.hpp"
#include "common/yaml/Settings.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace systole::rigid {

class TrajectoryWriter {
public:
  /// Creates `directory` if needed and opens one file per body, writing the header. Throws
  /// systole::Error naming the path when a file cannot be opened.
  TrajectoryWriter(const std::string& directory, const RigidSystem& system);

  /// Appends one row per body for the system's current state.
  void write(const RigidSystem& system);

  const std::vector<std::string>& paths() const { return paths_; }

private:
  std::vector<std::string> paths_;
  std::vector<std::unique_ptr<std::ofstream>> files_;
};

} // namespace systole::rigid
