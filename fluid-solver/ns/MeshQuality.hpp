#pragma once
// Element quality of a (moved) mesh: signed volume relative to the reference cell (the Jacobian
// of the motion) and the mean-ratio shape measure (1 for an equilateral cell, → 0 degenerate).
#include "fluid-solver/ns/FluidMesh.hpp"

#include <string>

namespace systole::fluid::ns {

struct MeshQuality {
  double minJacobian = 0.0;  ///< min over cells of volume / reference volume
  int worstCell = -1;        ///< the cell attaining minJacobian
  double minMeanRatio = 0.0;
  double averageMeanRatio = 0.0;
};

/// Quality of `mesh`'s cells at vertex positions `vertices`.
MeshQuality measureQuality(const FluidMesh& mesh, const Eigen::Matrix3Xd& vertices);

/// Throws DataError "fluid mesh at step S (t = …): cell C inverted (volume ratio …) …" when a cell
/// has non-positive volume; `where` names the step and time for the message.
void requirePositiveVolumes(const MeshQuality& quality, const std::string& where);

} // namespace systole::fluid::ns
