#pragma once
// The finite-element discretization of a hyperelastic solid in the total Lagrangian form: all
// integrals over the reference (undeformed) mesh, unknown = nodal displacement u (node-major,
// dim components per node). Assembles the internal force f_int(u) = ∫ F S : ∇_X N dV and its
// consistent tangent (material + geometric part), the consistent mass matrix, and the external
// loads: gravity (dead), traction per reference area (dead) and pressure on facets, either
// following the deformed surface (-p n da in the current configuration) or dead (reference
// normal; used with the small-strain law), and the load stiffness of the follower pressure.
//
// Borrowed: nothing. The model owns its mesh and load data.
#include "common/fem/Mesh.hpp"
#include "common/fem/SparseMatrix.hpp"
#include "solid-solver/fe/Material.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace systole::solid {

/// Pressure (scalar per node, positive pushes into the body) or traction (dim values per node)
/// on the facets of one boundary group.
struct SurfaceLoad {
  std::string group;
  bool isPressure = true;
  bool follower = true;            ///< pressure only: act on the deformed surface
  std::vector<fem::CellBlock> facets;
  std::vector<std::vector<int>> signs; ///< per block: ±1 making the facet normal outward
  std::vector<int> nodes;          ///< the group's nodes (sorted)
  std::vector<double> values;      ///< per entry of `nodes`: 1 (pressure) or dim numbers
};

class SolidModel {
public:
  /// Validates the mesh (throws DataError for inverted cells) and the material.
  SolidModel(fem::Mesh mesh, Material material);

  const fem::Mesh& mesh() const { return mesh_; }
  const Material& material() const { return material_; }
  int dimension() const { return mesh_.dimension; }
  int dofCount() const { return mesh_.nodeCount() * dimension(); }
  const std::shared_ptr<const fem::SparsityPattern>& pattern() const { return pattern_; }

  // --- constraints -------------------------------------------------------------------------
  /// Fixes component `k` of every node of boundary group `group` to `value`.
  void fixGroup(const std::string& group, int component, double value);
  /// Symmetry plane: the group must lie in x_k = const for some axis k; fixes u_k there.
  void symmetryGroup(const std::string& group);
  void fixDof(int dof, double value);
  const std::vector<char>& fixed() const { return fixed_; }
  /// Prescribed values on fixed dofs (0 elsewhere).
  const Eigen::VectorXd& prescribed() const { return prescribed_; }

  // --- loads -------------------------------------------------------------------------------
  void setGravity(const Eigen::VectorXd& g) { gravity_ = g; }
  /// Adds a uniform load on `group` and returns its index (values can be changed later, e.g.
  /// by coupling). Pressure: value[0]; traction: dim values.
  int addSurfaceLoad(const std::string& group, bool isPressure, bool follower,
                     const std::vector<double>& value);
  SurfaceLoad& surfaceLoad(int index) { return loads_[index]; }
  const std::vector<SurfaceLoad>& surfaceLoads() const { return loads_; }

  // --- parallel ----------------------------------------------------------------------------
  /// Runs on `size` MPI ranks: this rank assembles only the cells of its part (fem::
  /// partitionCells). Force vectors are summed over the ranks (every rank gets the full vector);
  /// matrices stay partial, for fem::DistributedPetscSolver to sum.
  void setOwnership(int rank, int size);
  int rankCount() const { return size_; }
  /// Sums a vector assembled from this rank's cells over all ranks (no-op on one rank).
  void sumOverRanks(Eigen::VectorXd& v) const;

  // --- assembly ----------------------------------------------------------------------------
  /// f_int(u) and, when K is given, the tangent ∂f_int/∂u (K is zeroed first).
  void internalForce(const Eigen::VectorXd& u, Eigen::VectorXd& f, fem::SparseMatrix* K) const;
  /// f_ext(u) × loadFactor (u matters for follower pressure only).
  void externalForce(const Eigen::VectorXd& u, double loadFactor, Eigen::VectorXd& f) const;
  /// Adds the load stiffness -∂f_ext/∂u × loadFactor of the follower pressures to K (the
  /// tangent of R = f_int - f_ext): the linearisation of -p n da on the deformed surface,
  ///   K_ab += ∫ p N_a ∂(n da)/∂x_b,  ∂(n da) = ∂x,ξ × x,η + x,ξ × ∂x,η (3D; 2D: x,ξ rotated).
  /// Not symmetric element by element; the assembled sum is symmetric when p is uniform and the
  /// surface's boundary edges are fixed or lie on symmetry planes. K under MPI is this rank's
  /// part: rank 0 adds the whole surface. False when there is no follower load (K untouched).
  bool addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const;
  bool hasFollowerLoad() const;
  /// Consistent mass matrix ∫ ρ0 N_a N_b dV (zeroed first).
  void massMatrix(fem::SparseMatrix& M) const;

private:
  fem::Mesh mesh_;
  Material material_;
  std::shared_ptr<const fem::SparsityPattern> pattern_;
  std::vector<char> fixed_;
  Eigen::VectorXd prescribed_;
  Eigen::VectorXd gravity_;
  std::vector<SurfaceLoad> loads_;
  int rank_ = 0, size_ = 1;
  std::vector<std::vector<int>> owner_; ///< per block, per cell: owning rank (empty: all mine)
  bool mine(std::size_t block, int cell) const { return owner_.empty() || owner_[block][cell] == rank_; }
  /// Facet `c` of `block` (one of `load`'s): its node coordinates, moved by `u` when `deformed`,
  /// and each node's entry in `load.nodes` (where its values are).
  void loadFacet(const SurfaceLoad& load, const fem::CellBlock& block, int c, const Eigen::VectorXd& u,
                 bool deformed, Eigen::MatrixXd& x, std::vector<int>& entries) const;
};

} // namespace systole::solid
