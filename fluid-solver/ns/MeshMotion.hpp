#pragma once
// Interior mesh motion from prescribed boundary displacements (seed § 2.5). Two methods:
//
//  laplacian-smoothing  seed eq. 4 with the distance weighting that follows it: each interior
//                       vertex takes the 1/distance-weighted mean of its neighbours' displacements
//                       (Jacobi sweeps, as eq. 4 writes them), starting from the previous step's
//                       field, until the largest incremental displacement of a sweep is below
//                       `tolerance` × the smallest edge length of the reference mesh.
//  harmonic             harmonic extension ∇·(k ∇d) = 0 with P1 elements and Jacobian-based
//                       stiffening k_e = (V_max / V_e)^χ on the reference mesh (Tezduyar et al.):
//                       small cells, typically the boundary-layer ones, move almost rigidly. One
//                       sparse Cholesky factorization (CHOLMOD), reused for every step. Faster and
//                       more robust than the smoothing. With `incremental`, each step instead
//                       solves for its increment on the previous step's mesh, stiffened by that
//                       mesh's cell volumes (one factorization per step, reused by the coupling
//                       iterations of a window): a linear extension of the total displacement
//                       shears the cells around a boundary that rotates far (the Turek–Hron
//                       FSI2 flag's tip turns about 20°), the increments stay small. But the
//                       result depends on the path: over many swings the cells' shapes drift
//                       (FSI2 on its default mesh: worst mean ratio 0.26 at t = 8 s, 0.0001 at
//                       13 s); biharmonic has no such drift.
//  biharmonic           ∇·(k∇(∇·(k∇d))) = 0 with d given and ∂d/∂n = 0 on the boundary (mixed P1,
//                       Ciarlet–Raviart, one sparse LU reused for every step): the cells next to
//                       a boundary move with it almost rigidly, so a boundary that turns far
//                       keeps its corner cells, and the result depends on the boundary's
//                       position only (no drift over many swings; FSI2 on its default mesh to
//                       15 s: worst mean ratio 0.45). About twice the unknowns.
//
// Every vertex on a boundary group is prescribed (zero unless given); the rest move.
#include "fluid-solver/ns/FluidMesh.hpp"

#include <memory>
#include <vector>

namespace systole::fluid::ns {

enum class MeshMotionMethod { LaplacianSmoothing, Harmonic, Biharmonic };

struct MeshMotionSettings {
  MeshMotionMethod method = MeshMotionMethod::Harmonic;
  double tolerance = 1e-4;  ///< smoothing: stop when max increment < tolerance × smallest edge
  int maxSweeps = 100000;   ///< smoothing: error beyond this many sweeps
  double stiffening = 1.0;  ///< harmonic: χ
  bool incremental = false; ///< harmonic: on the previous step's mesh instead of the reference
};

struct MeshMotionReport {
  int sweeps = 0;               ///< smoothing sweeps (0 for harmonic)
  double lastIncrement = 0.0;   ///< largest vertex increment of the last sweep [m]
  double threshold = 0.0;       ///< tolerance × smallest edge [m]
};

class MeshMotion {
public:
  /// `mesh`: the reference configuration; borrowed, must outlive this object.
  MeshMotion(const FluidMesh& mesh, const MeshMotionSettings& settings);
  ~MeshMotion();

  /// True for vertices whose displacement is prescribed (on a boundary group).
  const std::vector<bool>& prescribed() const { return prescribed_; }
  double smallestEdge() const { return smallestEdge_; }

  /// Displacement of every vertex from the reference mesh. `boundary`: 3 × vertices, read only at
  /// prescribed vertices; `previous`: last step's full field (start of the smoothing).
  Eigen::Matrix3Xd solve(const Eigen::Matrix3Xd& boundary, const Eigen::Matrix3Xd& previous,
                         MeshMotionReport* report = nullptr) const;

private:
  Eigen::Matrix3Xd smooth(const Eigen::Matrix3Xd& boundary, const Eigen::Matrix3Xd& previous,
                          MeshMotionReport* report) const;
  Eigen::Matrix3Xd harmonic(const Eigen::Matrix3Xd& boundary, const Eigen::Matrix3Xd& previous) const;
  /// The stiffened Laplacian on the mesh displaced by `base`, factorized.
  void factorize(const Eigen::Matrix3Xd& base) const;

  const FluidMesh& mesh_;
  MeshMotionSettings settings_;
  std::vector<bool> prescribed_;
  double smallestEdge_ = 0.0;
  std::vector<std::vector<std::pair<int, double>>> neighbours_; // vertex → (neighbour, weight)
  struct Factorization;
  // A cache: rebuilt by solve() when an incremental motion starts from a new previous step.
  mutable std::unique_ptr<Factorization> factorization_;
  mutable Eigen::Matrix3Xd base_; ///< the displacement the factorization's mesh has
};

} // namespace systole::fluid::ns
