#pragma once
// The finite-element discretization of a hyperelastic solid in the total Lagrangian form: all
// integrals over the reference (undeformed) mesh, unknown = nodal displacement u (node-major,
// dim components per node). Assembles the internal force f_int(u) = ∫ F S : ∇_X N dV and its
// consistent tangent (material + geometric part), the consistent mass matrix, and the external
// loads (SurfaceLoadKind): gravity (dead), pressure and traction on facets, and nodal forces.
// A follower load acts on the deformed surface; its load stiffness is addLoadStiffness.
//
// Cells are evaluated by fixed-size kernels per cell type (ElementKernel.hpp) with the shape
// functions tabulated once at the quadrature points, so assembly does not allocate.
//
// Borrowed: nothing. The model owns its mesh and load data.
#include "common/fem/Mesh.hpp"
#include "common/fem/SparseMatrix.hpp"
#include "solid-solver/fe/Material.hpp"

#include <Eigen/Dense>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace systole::solid {

/// What the values of a SurfaceLoad are, per node of its group:
///  - Pressure: p [Pa] (1 value), positive pushes into the body: -p n da, on the deformed
///    surface when `follower` (else the reference normal and area: small-strain use);
///  - Traction: t [Pa] (dim values), force per area: per DEFORMED area when `follower` (a Cauchy
///    traction, ∫ N t da; what a fluid writes), per REFERENCE area otherwise (∫ N t dA, dead:
///    the scene's loads.surface traction);
///  - Force: nodal forces [N; N/m in 2D] (dim values) added to f_ext as they are, independent of
///    the configuration (what a conservative mapping delivers).
enum class SurfaceLoadKind { Pressure, Traction, Force };

/// A load on the facets (or, for Force, the nodes) of one boundary group.
struct SurfaceLoad {
  std::string group;
  SurfaceLoadKind kind = SurfaceLoadKind::Pressure;
  bool follower = true;                 ///< Pressure/Traction: act on the deformed surface
  std::vector<fem::CellBlock> facets;
  std::vector<std::vector<int>> signs;  ///< per block: ±1 making the facet normal outward
  std::vector<std::vector<int>> entries; ///< per block, per facet node (cell by cell): its index in `nodes`
  std::vector<int> nodes;               ///< the group's nodes (sorted)
  std::vector<double> values;           ///< per entry of `nodes`: valuesPerNode() numbers
  int valuesPerNode(int dim) const { return kind == SurfaceLoadKind::Pressure ? 1 : dim; }
};

/// A boundary group as linear pieces over the entries of its SurfaceLoad::nodes (the coupling
/// vertices), each oriented so that its normal by the right-hand rule points out of the solid:
/// for an edge a→b in 2D, n = (b - a) × e_z; for a triangle (a, b, c), n ∝ (b - a) × (c - a).
struct SurfacePieces {
  std::vector<std::array<int, 2>> edges;     ///< 2D meshes
  std::vector<std::array<int, 3>> triangles; ///< 3D meshes
  std::vector<std::array<int, 4>> quads;     ///< 3D meshes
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
  /// Adds a uniform load of `kind` on boundary group `group` and returns its index (values can
  /// be changed later, e.g. by coupling): `value` has valuesPerNode numbers. `follower` is
  /// ignored for Force.
  int addSurfaceLoad(const std::string& group, SurfaceLoadKind kind, bool follower,
                     const std::vector<double>& value);
  SurfaceLoad& surfaceLoad(int index) { return loads_[index]; }
  const SurfaceLoad& surfaceLoad(int index) const { return loads_[index]; }
  const std::vector<SurfaceLoad>& surfaceLoads() const { return loads_; }
  /// The facets of load `index`'s group as linear pieces (fem::linearPiecesOf: Line3 → 2 edges,
  /// Tri6 → 4 triangles, Quad8 → 4 triangles + 1 quad, Quad9 → 4 quads) over its `nodes`,
  /// oriented outward (fem::outwardSigns). Straight-sided facets are covered exactly.
  SurfacePieces surfacePieces(int index) const;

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
  /// f_ext(u) × loadFactor (u matters for follower loads only). Every rank gets all of it.
  void externalForce(const Eigen::VectorXd& u, double loadFactor, Eigen::VectorXd& f) const;
  /// The total force of surface load `index` at u [N; N/m in 2D]: the sum of its nodal forces
  /// (for Force, of the values given; otherwise ∫ t da, on the deformed surface for followers).
  Eigen::Vector3d loadResultant(int index, const Eigen::VectorXd& u) const;
  /// Adds the load stiffness -∂f_ext/∂u × loadFactor of the follower loads to K (the tangent
  /// of R = f_int - f_ext). Pressure: the linearisation of -p n da on the deformed surface,
  ///   K_ab += ∫ p N_a ∂(n da)/∂x_b,  ∂(n da) = ∂x,ξ × x,η + x,ξ × ∂x,η (3D; 2D: x,ξ rotated);
  /// traction: K_ab -= ∫ N_a t ⊗ ∂(da)/∂x_b. Not symmetric element by element; for a uniform
  /// pressure the assembled sum is symmetric when the surface's boundary edges are fixed or lie
  /// on symmetry planes. K under MPI is this rank's part: rank 0 adds the whole surface. False
  /// when there is no follower load (K untouched).
  bool addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const;
  bool hasFollowerLoad() const;
  /// The stored energy ∫ Ψ(F(u)) dV [J; J/m in 2D] (summed over the ranks).
  double strainEnergy(const Eigen::VectorXd& u) const;
  /// Consistent mass matrix ∫ ρ0 N_a N_b dV (zeroed first).
  void massMatrix(fem::SparseMatrix& M) const;

private:
  void addSurfaceLoadForce(const SurfaceLoad& load, const Eigen::VectorXd& u, double loadFactor,
                           Eigen::VectorXd& f) const;

  fem::Mesh mesh_;
  Material material_;
  std::shared_ptr<const fem::SparsityPattern> pattern_;
  std::vector<char> fixed_;
  Eigen::VectorXd prescribed_;
  Eigen::VectorXd gravity_;
  Eigen::VectorXd nodalMass_; ///< ∫ ρ0 N_a dV over the whole mesh: gravity is nodalMass_ × g
  std::vector<std::vector<int>> scatter_; ///< per cell block: SparsityPattern::nodeBlockOffsets
  /// Per cell block, cell by cell: ElementKernel::cacheGradients (X never moves: the Jacobians
  /// were a third of a residual's work on the flag). Empty blocks when the whole would pass
  /// 32 MiB (large 3D meshes recompute them).
  std::vector<std::vector<double>> gradients_;
  std::vector<SurfaceLoad> loads_;
  int rank_ = 0, size_ = 1;
  std::vector<std::vector<int>> owner_; ///< per block, per cell: owning rank (empty: all mine)
  bool mine(std::size_t block, int cell) const { return owner_.empty() || owner_[block][cell] == rank_; }
};

} // namespace systole::solid
