#pragma once
// Implicit incompressible Navier–Stokes (or Stokes) in ALE form on a moving triangle/tetrahedron
// mesh, BDF1/BDF2 in time (variable step), Newton, Picard or semi-implicit (one linear solve per
// step), with one of two elements (NavierStokesSettings::element), each a kernel run by
// CellAssembly: Taylor–Hood P2–P1 (TaylorHoodKernel) or stabilized equal-order P1–P1
// (StabilizedP1Kernel). Everything else — time levels, boundary conditions, forces, checkpoints
// (FlowState), the linear solves — is shared; only the velocity node layout (VelocitySpace) differs.
//
// Why Taylor–Hood (the default): inf-sup stable without stabilization parameters, so nothing has
// to be tuned per mesh or time step, the discrete velocity is exactly divergence-free against P1,
// and the velocity converges at third order (L²) — the accuracy the Schäfer–Turek and Turek–Hron
// forces demand. Its saddle-point system is handled by MUMPS (2D) or a Schur field-split with
// hypre (3D).
// Why P1–P1 as well: on the same tetrahedra it has ~5× fewer unknowns (vertices only: fewer
// than the cells of a finite-volume code), and with the semi-implicit step its system is linear
// and, at the small time steps of pulsatile flow, mass-dominated, so GMRES + ILU(0) solves it in
// ~20 iterations with a factorization kept across steps: the choice for speed (bench/fluid), at
// second instead of third order. On one rank its Jacobian is assembled node by node straight into
// PETSc's blocked matrix (BlockMatrix, in reverse Cuthill–McKee order), and each semi-implicit
// Krylov solve starts from the extrapolated velocity and pressure.
//
// The mesh moves by vertex positions given to step(); edge nodes follow (straight cells). The
// mesh velocity is the BDF derivative of the node positions with the same coefficients as the
// flow, so walls and fluid share one consistent velocity.
//
// Parallel (under mpirun, PETSC_COMM_WORLD of more than one rank): the mesh is replicated on
// every rank and its cells are partitioned by fem::partitionCells; each rank assembles its own
// cells only, residuals are summed over the ranks (every rank holds the full vector), and the
// partial Jacobians are summed into one distributed MatMPIAIJ by fem::DistributedPetscSolver,
// which returns the full Newton update on every rank. So every rank holds the whole state
// (replicated, not distributed: memory does not shrink with the rank count), and the work that
// is split is the cell assembly and the linear solve.
#include "common/fem/SparseMatrix.hpp"
#include "fluid-solver/ns/FluidMesh.hpp"
#include "fluid-solver/ns/NavierStokesSettings.hpp"
#include "fluid-solver/ns/VelocitySpace.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace systole::fem {
class LinearSolver;
}

namespace systole::fluid::ns {

class BlockMatrix;
class CellAssembly;

/// Everything needed to repeat a time step exactly (implicit coupling checkpoints).
struct FlowState {
  double time = 0.0;
  int step = 0;
  double previousDt = 0.0;            ///< 0 before the first step (BDF2 starts with BDF1)
  Eigen::Matrix3Xd vertices;          ///< mesh at `time`
  Eigen::Matrix3Xd previousVertices;  ///< mesh one step earlier
  Eigen::Matrix3Xd velocity;          ///< 3 × velocity nodes (VelocitySpace)
  Eigen::Matrix3Xd previousVelocity;  ///< one step earlier
  Eigen::VectorXd pressure;           ///< per vertex
  Eigen::VectorXd previousPressure;   ///< one step earlier (the semi-implicit initial guess)
  std::vector<double> outletFlow;     ///< Q per boundary condition (outflow, last step)
  std::vector<double> windkessel;     ///< P_d per boundary condition
};

struct StepReport {
  int nonlinearIterations = 0;
  int linearIterations = 0; ///< summed over nonlinear iterations
  int factorizations = 0;   ///< LU factorizations (or preconditioner setups), one rank
  double seconds = 0.0;
  // Wall-time split of `seconds` (one rank; the rest is boundary rows, state and vector work):
  double assemblySeconds = 0.0;       ///< cell loop and boundary tractions
  double matrixSeconds = 0.0;         ///< handing the matrix to PETSc
  double preconditionerSeconds = 0.0; ///< preconditioner setup (factorization, AMG hierarchy)
  double krylovSeconds = 0.0;         ///< the Krylov iterations
};

class NavierStokesSolver {
public:
  NavierStokesSolver(FluidMesh mesh, NavierStokesSettings settings);
  ~NavierStokesSolver();

  const FluidMesh& mesh() const { return mesh_; } ///< reference (initial) configuration
  const VelocitySpace& space() const { return space_; }
  const NavierStokesSettings& settings() const { return settings_; }
  const FlowState& state() const { return state_; }
  void setState(const FlowState& state) { state_ = state; }
  int unknownCount() const { return dim_ * space_.nodeCount() + space_.vertexCount(); }

  /// Solves the steady problem on the current mesh at the current time (scheme ignored).
  StepReport solveSteady();
  /// Advances by dt with the mesh moving to `newVertices` (3 × vertices) at the new time level.
  /// Throws DataError naming the step and cell if a cell is inverted there.
  StepReport step(double dt, const Eigen::Matrix3Xd& newVertices);
  /// Advances by dt on a mesh that does not move.
  StepReport step(double dt) { return step(dt, state_.vertices); }

  /// Force of the fluid on the walls of `groups` [N, or N/m in 2D], from the discrete momentum
  /// residual at the nodes of those groups (consistent with the weak form, so it equals the
  /// volume-integral force evaluation of John & Matthies).
  Eigen::Vector3d force(const std::vector<std::string>& groups) const;
  /// Force of the fluid on each velocity node of the walls (3 × nodes) [N]; zero before a solve.
  Eigen::Matrix3Xd nodalForces() const;
  /// Moment about `centre` of the same force distribution [N m].
  Eigen::Vector3d moment(const std::vector<std::string>& groups, const Eigen::Vector3d& centre) const;
  /// ∫ u·n over `group` with n the outward normal [m³/s] (m²/s in 2D).
  double flowRate(const std::string& group) const;
  /// Velocity and pressure at a point; std::nullopt outside the mesh.
  std::optional<Eigen::Vector3d> velocityAt(const Eigen::Vector3d& point) const;
  std::optional<double> pressureAt(const Eigen::Vector3d& point) const;
  /// Outward unit normal, area-weighted over `group` at the current mesh.
  Eigen::Vector3d groupNormal(const std::string& group) const;
  /// Per facet of `group` (FluidMesh::boundary order), the vertex of its cell opposite it: the
  /// fluid side, which orients the facet. Throws ConfigError for a group without a condition.
  const std::vector<int>& fluidSideVertices(const std::string& group) const;

private:
  struct TimeLevel {
    double alpha = 0.0;             // α0/Δt
    Eigen::Matrix3Xd history;       // Σ α_k u^k/Δt at nodes
    Eigen::Matrix3Xd meshVelocity;  // at nodes
    Eigen::Matrix3Xd nodes;         // velocity node positions at the new level
    Eigen::Matrix3Xd vertices;
    Eigen::Matrix3Xd advecting;     // semi-implicit: the extrapolated velocity; else empty
    Eigen::VectorXd pressureGuess;  // semi-implicit: the extrapolated pressure; else empty
    Eigen::VectorXd guess;          // Newton's first iterate; empty: the last state
    double dt = 0.0;                // 0: steady
    double time = 0.0;
  };
  // The constructor's steps.
  void findFacetOpposites();
  /// blocks_ or jacobian_, and the point-wise sparsity pattern (empty rows with blocks_).
  std::shared_ptr<fem::SparsityPattern> buildJacobianStorage();
  void setUpLinearSolver();
  void setInitialState();

  class StepIteration; // the nonlinear iteration of solve() (NavierStokesIteration.cpp)
  /// The time level of a step of dt to `newVertices` from the state (BDF coefficients, mesh velocity).
  TimeLevel nextLevel(double dt, const Eigen::Matrix3Xd& newVertices) const;
  void advanceWindkessels(double dt);
  StepReport solve(const TimeLevel& level);
  /// The residual and, when `withJacobian`, the Jacobian (into blocks_ or jacobian_).
  void assemble(const TimeLevel& level, const Eigen::VectorXd& x, Eigen::VectorXd& residual,
                bool withJacobian);
  int linearSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reusePreconditioner,
                  const Eigen::VectorXd* guess = nullptr);
  void applyDirichlet(const Eigen::VectorXd& fixed, const Eigen::VectorXd& x,
                      Eigen::VectorXd& residual, bool withJacobian);
  void addBoundaryTractions(const TimeLevel& level, Eigen::VectorXd& residual) const;
  /// Dirichlet values per unknown (NaN where free) at the new level.
  Eigen::VectorXd dirichletValues(const TimeLevel& level) const;
  /// Per node of `groupNodes`, the shape of the inlet's velocity (1, or parabolic) at `level`;
  /// `n` is the inlet's outward normal there.
  std::vector<double> inletProfile(const BoundaryCondition& inlet, const Eigen::Vector3d& n,
                                   const std::vector<int>& groupNodes, const TimeLevel& level) const;
  /// Outward unit normal, area-weighted over `group` (which has a condition) at `vertices`.
  Eigen::Vector3d groupNormal(const std::string& group, const Eigen::Matrix3Xd& vertices) const;
  Eigen::VectorXd packState() const { return pack(state_.velocity, state_.pressure); }
  Eigen::VectorXd pack(const Eigen::Matrix3Xd& velocity, const Eigen::VectorXd& pressure) const;
  void unpackState(const Eigen::VectorXd& x);
  void checkCells(const Eigen::Matrix3Xd& vertices) const;
  double flowRate(const std::string& group, const Eigen::Matrix3Xd& vertices,
                  const Eigen::Matrix3Xd& velocity) const;
  Eigen::Vector3d facetNormal(const std::array<int, 3>& facet, const Eigen::Matrix3Xd& vertices,
                              int opposite, double& measure) const;
  bool locate(const Eigen::Vector3d& point, int& cell, Eigen::Vector4d& lambda) const;

  FluidMesh mesh_;
  NavierStokesSettings settings_;
  int dim_;
  VelocitySpace space_;
  std::map<std::string, std::vector<int>> facetOpposite_; // per group facet: opposite vertex
  std::unique_ptr<fem::SparseMatrix> jacobian_; // point-wise CSR (null when blocks_ is used)
  // One rank, P1–P1 with ilu: the Jacobian node by node, assembled in place and factorized by
  // PETSc without a copy (BlockMatrix.hpp). Declared before linearSolver_, whose matrix holds
  // its values: the solver goes first and hands them back (PetscLinearSolver.hpp).
  std::unique_ptr<BlockMatrix> blocks_;
  std::vector<int> fixedRows_;  // blocks_: the Dirichlet rows of the last assembly
  std::vector<double> rawRows_; // and their values before they became identity rows
  std::unique_ptr<CellAssembly> cells_; // this rank's cells, with the element's kernel
  std::optional<fem::SparseMatrix> rawMatrix_; // Jacobian before the boundary rows (linear steps)
  int setupIterations_ = 0, lastIterations_ = 0; // Krylov counts: after the last ILU setup, last
  std::unique_ptr<PetscLinearSolver> linearSolver_;       // one rank
  std::unique_ptr<fem::LinearSolver> distributedSolver_; // several ranks
  int rank_ = 0, ranks_ = 1;
  std::vector<int> ownedCells_; // the cells this rank assembles (all of them on one rank)
  FlowState state_;
  Eigen::VectorXd lastResidual_; // momentum residual without boundary rows, for forces
  Eigen::VectorXd lastAnswer_;   // of the last step, which started from step lastStart_
  int lastStart_ = -1;
  double lastStartTime_ = 0.0, lastDt_ = 0.0;
  bool pinPressure_ = false;
};

} // namespace systole::fluid::ns
