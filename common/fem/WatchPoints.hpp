#pragma once
// Values of a nodal field at named watch points, one CSV per point (`<dir>/watch-<name>.csv`,
// columns time and the field's components). A watch point reads the node nearest to it; the
// distance is reported so a user sees when the point is not on a node.
#include "common/fem/Mesh.hpp"

#include <Eigen/Dense>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace systole::fem {

struct WatchPoint {
  std::string name;
  Eigen::Vector3d point;
};

class WatchPointWriter {
public:
  /// `columns` names the field's components (e.g. {"ux","uy"}). Throws Error when a file cannot
  /// be created.
  WatchPointWriter(const std::string& dir, const Mesh& mesh, std::vector<WatchPoint> points,
                   std::vector<std::string> columns);
  /// One row per point: time, then values[node × columns + k].
  void write(double time, const std::vector<double>& values);
  /// The node each point reads and its distance from the point.
  int nodeOf(int point) const { return nodes_[point]; }
  double distanceOf(int point) const { return distances_[point]; }

private:
  std::vector<WatchPoint> points_;
  std::vector<int> nodes_;
  std::vector<double> distances_;
  int components_;
  std::vector<std::unique_ptr<std::ofstream>> files_;
};

/// The node of `mesh` nearest to `point`.
int nearestNode(const Mesh& mesh, const Eigen::Vector3d& point, double* distance = nullptr);

} // namespace systole::fem
