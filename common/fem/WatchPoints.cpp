#include "common/fem/WatchPoints.hpp"

#include "common/Error.hpp"

#include <filesystem>
#include <limits>

namespace systole::fem {

int nearestNode(const Mesh& mesh, const Eigen::Vector3d& point, double* distance) {
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int n = 0; n < mesh.nodeCount(); ++n) {
    const double d = (mesh.point(n) - point).norm();
    if (d < bestDistance) bestDistance = d, best = n;
  }
  if (distance) *distance = bestDistance;
  return best;
}

WatchPointWriter::WatchPointWriter(const std::string& dir, const Mesh& mesh,
                                   std::vector<WatchPoint> points, std::vector<std::string> columns)
    : points_(std::move(points)), components_(static_cast<int>(columns.size())) {
  std::filesystem::create_directories(dir);
  for (const auto& p : points_) {
    double distance = 0;
    nodes_.push_back(nearestNode(mesh, p.point, &distance));
    distances_.push_back(distance);
    const std::string path = dir + "/watch-" + p.name + ".csv";
    auto file = std::make_unique<std::ofstream>(path);
    if (!*file) throw Error(path + ": cannot create the watch-point file");
    *file << "time";
    for (const auto& c : columns) *file << "," << c;
    *file << "\n";
    file->precision(12);
    files_.push_back(std::move(file));
  }
}

void WatchPointWriter::write(double time, const std::vector<double>& values) {
  for (std::size_t p = 0; p < points_.size(); ++p) {
    auto& out = *files_[p];
    out << time;
    for (int k = 0; k < components_; ++k) out << "," << values[nodes_[p] * components_ + k];
    out << "\n";
    out.flush();
  }
}

} // namespace systole::fem
