#include "fluid-solver/ns/MeshQuality.hpp"

#include "common/Error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace systole::fluid::ns {
namespace {

double meanRatio(const FluidMesh& mesh, const Eigen::Matrix3Xd& x, int c, double volume) {
  const auto& cell = mesh.cells[c];
  double squares = 0.0;
  for (int a = 0; a <= mesh.dim; ++a)
    for (int b = a + 1; b <= mesh.dim; ++b) squares += (x.col(cell[a]) - x.col(cell[b])).squaredNorm();
  if (volume <= 0) return 0.0;
  if (mesh.dim == 2) return 4.0 * std::sqrt(3.0) * volume / squares;
  return 12.0 * std::pow(3.0 * volume, 2.0 / 3.0) / squares;
}

} // namespace

MeshQuality measureQuality(const FluidMesh& mesh, const Eigen::Matrix3Xd& vertices) {
  MeshQuality quality;
  quality.minJacobian = std::numeric_limits<double>::max();
  quality.minMeanRatio = std::numeric_limits<double>::max();
  double sum = 0.0;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const double volume = mesh.signedVolume(vertices, c);
    const double jacobian = volume / mesh.signedVolume(mesh.points, c);
    if (jacobian < quality.minJacobian) {
      quality.minJacobian = jacobian;
      quality.worstCell = c;
    }
    const double ratio = meanRatio(mesh, vertices, c, volume);
    quality.minMeanRatio = std::min(quality.minMeanRatio, ratio);
    sum += ratio;
  }
  quality.averageMeanRatio = sum / std::max(1, mesh.cellCount());
  return quality;
}

void requirePositiveVolumes(const MeshQuality& quality, const std::string& where) {
  if (quality.minJacobian > 0.0) return;
  std::ostringstream message;
  message << "fluid mesh " << where << ": cell " << quality.worstCell
          << " is inverted (volume / reference volume = " << quality.minJacobian
          << "); the wall displacement exceeds what the mesh motion can absorb: use "
             "mesh-motion: harmonic, smaller steps, or remesh";
  throw DataError(message.str());
}

} // namespace systole::fluid::ns
