#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include "fluid-solver/ns/BlockMatrix.hpp"
#include "fluid-solver/ns/CellAssembly.hpp"

#include "common/Error.hpp"
#include "common/fem/DistributedPetscSolver.hpp"
#include "common/fem/Partition.hpp"
#include "common/fem/PetscSession.hpp"

#include <petscsys.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

namespace systole::fluid::ns {
namespace {

long long faceKey(std::array<int, 3> v, int dim, long long n) {
  if (dim == 2) v[2] = -1;
  // Sort the three entries (an unused third one is −1 and sorts first, harmlessly).
  if (v[0] > v[1]) std::swap(v[0], v[1]);
  if (v[1] > v[2]) std::swap(v[1], v[2]);
  if (v[0] > v[1]) std::swap(v[0], v[1]);
  return ((v[0] + 1) * n + v[1]) * n + v[2];
}

// The element and the linear solver must fit together.
void requireElementFits(const NavierStokesSettings& settings) {
  const bool p1 = settings.element == FlowElement::StabilizedP1;
  // The P1 kernel's Jacobian freezes the convecting velocity and τ (StabilizedP1Kernel.hpp).
  if (p1 && settings.linearization == Linearization::Newton)
    throw ConfigError("fluid: linearization newton is not available with element p1p1; use "
                      "semi-implicit or picard");
  // ILU needs the pressure diagonal that only the stabilized element has.
  if (!p1 && settings.linear.kind == LinearSolverKind::Ilu)
    throw ConfigError("fluid: linear-solver ilu needs element p1p1 (Taylor-Hood has a zero "
                      "pressure block); use fieldsplit or direct");
}

// Per velocity node, the nodes it shares a cell with, sorted: all unknowns of a cell couple.
std::vector<std::vector<int>> nodeNeighbours(const VelocitySpace& space) {
  std::vector<std::set<int>> sets(space.nodeCount());
  for (const auto& cell : space.cellNodes())
    for (int a = 0; a < space.cellNodeCount(); ++a)
      for (int b = 0; b < space.cellNodeCount(); ++b) sets[cell[a]].insert(cell[b]);
  std::vector<std::vector<int>> neighbours(sets.size());
  for (std::size_t node = 0; node < sets.size(); ++node)
    neighbours[node].assign(sets[node].begin(), sets[node].end());
  return neighbours;
}

} // namespace

NavierStokesSolver::NavierStokesSolver(FluidMesh mesh, NavierStokesSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)), dim_(mesh_.dim),
      space_(mesh_, settings_.element == FlowElement::StabilizedP1 ? 1 : 2) {
  requireElementFits(settings_);
  findFacetOpposites();
  pinPressure_ = std::none_of(settings_.boundaries.begin(), settings_.boundaries.end(),
                              [](const BoundaryCondition& c) { return c.isNatural(); });
  const auto pattern = buildJacobianStorage();
  setUpLinearSolver();
  setInitialState();
  cells_ = CellAssembly::create(settings_.element, space_, *pattern, ownedCells_, blocks_.get());
  checkCells(state_.vertices);
}

// Every named group must exist; the opposite vertex of each boundary facet orients its normal.
void NavierStokesSolver::findFacetOpposites() {
  std::unordered_map<long long, int> wanted;
  for (const auto& condition : settings_.boundaries) {
    for (const auto& facet : mesh_.boundary(condition.group))
      wanted.emplace(faceKey(facet, dim_, mesh_.vertexCount()), -1);
    if (condition.isNatural()) {
      if (condition.kind == BoundaryCondition::Kind::Windkessel &&
          (condition.compliance <= 0 || condition.distalResistance <= 0))
        throw ConfigError("boundary '" + condition.group + "': a windkessel needs compliance > 0 "
                          "and distal-resistance > 0");
    }
  }
  for (const auto& cell : mesh_.cells)
    for (int skip = 0; skip <= dim_; ++skip) {
      std::array<int, 3> face{-1, -1, -1};
      for (int k = 0, slot = 0; k <= dim_; ++k)
        if (k != skip) face[slot++] = cell[k];
      const auto found = wanted.find(faceKey(face, dim_, mesh_.vertexCount()));
      if (found != wanted.end()) found->second = cell[skip];
    }
  for (const auto& condition : settings_.boundaries) {
    auto& opposite = facetOpposite_[condition.group];
    opposite.clear();
    for (const auto& facet : mesh_.boundary(condition.group)) {
      const int vertex = wanted.at(faceKey(facet, dim_, mesh_.vertexCount()));
      if (vertex < 0)
        throw ConfigError(mesh_.source + ": group '" + condition.group + "' has a facet that is "
                          "not a face of any cell; boundary groups must lie on the fluid boundary");
      opposite.push_back(vertex);
    }
  }
}

std::shared_ptr<fem::SparsityPattern> NavierStokesSolver::buildJacobianStorage() {
  const auto neighbours = nodeNeighbours(space_);
  // One rank, P1–P1 with ilu: the Jacobian is assembled node by node (BlockMatrix), no CSR.
  const bool blocked = settings_.element == FlowElement::StabilizedP1 && fem::worldSize() == 1 &&
                       settings_.linear.kind == LinearSolverKind::Ilu;
  auto pattern = std::make_shared<fem::SparsityPattern>();
  pattern->rows = unknownCount();
  pattern->rowStart.push_back(0);
  if (blocked) {
    blocks_ = std::make_unique<BlockMatrix>(neighbours, dim_ + 1);
    return pattern;
  }
  // Point-wise rows: a velocity component or (at a vertex) the pressure couples to every
  // velocity component and pressure of the nodes it shares a cell with.
  const int nodes = space_.nodeCount();
  std::vector<std::vector<int>> rows(unknownCount());
  for (int node = 0; node < nodes; ++node) {
    std::vector<int> columns;
    for (int j = 0; j < dim_; ++j)
      for (int other : neighbours[node]) columns.push_back(j * nodes + other);
    for (int other : neighbours[node])
      if (other < mesh_.vertexCount()) columns.push_back(dim_ * nodes + other);
    std::sort(columns.begin(), columns.end());
    for (int i = 0; i < dim_; ++i) rows[i * nodes + node] = columns;
    if (node < mesh_.vertexCount()) rows[dim_ * nodes + node] = columns;
  }
  pattern->rowStart.reserve(rows.size() + 1);
  for (const auto& row : rows) {
    pattern->columns.insert(pattern->columns.end(), row.begin(), row.end());
    pattern->rowStart.push_back(static_cast<int>(pattern->columns.size()));
  }
  jacobian_ = std::make_unique<fem::SparseMatrix>(pattern);
  return pattern;
}

void NavierStokesSolver::setUpLinearSolver() {
  const bool p1 = settings_.element == FlowElement::StabilizedP1;
  rank_ = fem::worldRank();
  ranks_ = fem::worldSize();
  if (ranks_ == 1) {
    ownedCells_.resize(mesh_.cellCount());
    for (int c = 0; c < mesh_.cellCount(); ++c) ownedCells_[c] = c;
    linearSolver_ = std::make_unique<PetscLinearSolver>(settings_.linear, dim_ * space_.nodeCount());
    return;
  }
  const auto owner = fem::partitionCells(mesh_.linearMesh(), ranks_).front();
  for (int c = 0; c < mesh_.cellCount(); ++c)
    if (owner[c] == rank_) ownedCells_.push_back(c);
  // Field-split over ranks finds the pressure block by its zero diagonal (Taylor–Hood has no
  // pressure–pressure term): the stabilized element, whose pressure block is not zero, does not.
  if (p1 && settings_.linear.kind == LinearSolverKind::FieldSplit)
    throw ConfigError("fluid: linear-solver fieldsplit with element p1p1 runs on one rank only; "
                      "use ilu or direct");
  distributedSolver_ = std::make_unique<fem::DistributedPetscSolver>(
      distributedSolverOptions(settings_.linear), settings_.linear.relativeTolerance);
}

void NavierStokesSolver::setInitialState() {
  if (dim_ == 2 && settings_.initialVelocity.z() != 0.0)
    throw ConfigError(mesh_.source + ": initial velocity has z = " +
                      std::to_string(settings_.initialVelocity.z()) + " on a 2D mesh; give "
                      "initial: {velocity: [ux, uy, 0]}");
  state_.vertices = mesh_.points;
  state_.previousVertices = mesh_.points;
  state_.velocity = settings_.initialVelocity.replicate(1, space_.nodeCount());
  state_.previousVelocity = state_.velocity;
  state_.pressure = Eigen::VectorXd::Constant(mesh_.vertexCount(), settings_.initialPressure);
  state_.previousPressure = state_.pressure;
  // Lumped outlets take the previous step's outflow: before the first step, the initial field's.
  state_.outletFlow.assign(settings_.boundaries.size(), 0.0);
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b)
    if (settings_.boundaries[b].isNatural())
      state_.outletFlow[b] = flowRate(settings_.boundaries[b].group);
  state_.windkessel.resize(settings_.boundaries.size());
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b)
    state_.windkessel[b] = settings_.boundaries[b].referencePressure;
}

NavierStokesSolver::~NavierStokesSolver() = default;

void NavierStokesSolver::checkCells(const Eigen::Matrix3Xd& vertices) const {
  for (int c = 0; c < mesh_.cellCount(); ++c) {
    const auto& cell = mesh_.cells[c];
    Eigen::Matrix3d edges = Eigen::Matrix3d::Identity();
    for (int k = 0; k < dim_; ++k) edges.col(k) = vertices.col(cell[k + 1]) - vertices.col(cell[0]);
    // In 2D the third column stays e_z and the edges have z = 0: the 3 × 3 determinant is the
    // 2 × 2 one, without a dynamic-size LU (this check runs every step).
    const double volume = edges.determinant();
    if (!(volume > 0.0))
      throw DataError("fluid mesh: cell " + std::to_string(c) + " is inverted (volume " +
                      std::to_string(volume) + ") at step " + std::to_string(state_.step + 1) +
                      "; the wall displacement is too large for the mesh motion");
  }
}

Eigen::VectorXd NavierStokesSolver::pack(const Eigen::Matrix3Xd& velocity,
                                         const Eigen::VectorXd& pressure) const {
  const int nodes = space_.nodeCount();
  Eigen::VectorXd x(unknownCount());
  for (int i = 0; i < dim_; ++i) x.segment(i * nodes, nodes) = velocity.row(i).transpose();
  x.tail(mesh_.vertexCount()) = pressure;
  return x;
}

void NavierStokesSolver::unpackState(const Eigen::VectorXd& x) {
  const int nodes = space_.nodeCount();
  for (int i = 0; i < dim_; ++i) state_.velocity.row(i) = x.segment(i * nodes, nodes).transpose();
  state_.pressure = x.tail(mesh_.vertexCount());
}

StepReport NavierStokesSolver::solveSteady() {
  TimeLevel level;
  level.alpha = 0.0;
  level.history = Eigen::Matrix3Xd::Zero(3, space_.nodeCount());
  level.meshVelocity = level.history;
  level.vertices = state_.vertices;
  level.nodes = space_.nodePositions(state_.vertices);
  level.time = state_.time;
  return solve(level);
}

StepReport NavierStokesSolver::step(double dt, const Eigen::Matrix3Xd& newVertices) {
  if (!(dt > 0)) throw DataError("fluid step: time step " + std::to_string(dt) + " must be > 0");
  checkCells(newVertices);
  TimeLevel level = nextLevel(dt, newVertices);
  const FlowState before = state_;
  // A repeated step (the next implicit coupling iteration of a window) starts Newton or Picard
  // from the last one's answer, which solves a nearby problem: only the iteration count depends
  // on it. (A new step does not extrapolate the last two levels: after an impulsive start that
  // guess has steep wall gradients whose Newton term made the Jacobian nearly singular, and
  // Newton diverged where it converges from the last state: the moving-wall channel test.)
  const bool iterative = settings_.model == FlowModel::NavierStokes && level.advecting.size() == 0;
  if (iterative && lastAnswer_.size() == unknownCount() && lastStart_ == state_.step &&
      lastStartTime_ == state_.time && lastDt_ == dt)
    level.guess = lastAnswer_;
  advanceWindkessels(dt);
  state_.previousVelocity = state_.velocity;
  state_.previousPressure = state_.pressure;
  state_.previousVertices = state_.vertices;
  state_.vertices = newVertices;
  StepReport report;
  try {
    try {
      report = solve(level);
    } catch (const DataError&) {
      if (level.guess.size() == 0) throw;
      level.guess.resize(0); // the iteration failed from the guess: once more from the state
      report = solve(level);
    }
  } catch (...) {
    state_ = before;
    throw;
  }
  lastAnswer_ = packState();
  lastStart_ = before.step;
  lastStartTime_ = before.time;
  lastDt_ = dt;
  state_.time = level.time;
  state_.step += 1;
  state_.previousDt = dt;
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b)
    if (settings_.boundaries[b].isNatural())
      state_.outletFlow[b] = flowRate(settings_.boundaries[b].group);
  return report;
}

NavierStokesSolver::TimeLevel NavierStokesSolver::nextLevel(double dt,
                                                           const Eigen::Matrix3Xd& newVertices) const {
  const bool second = settings_.scheme == TimeScheme::Bdf2 && state_.previousDt > 0;
  // Variable-step BDF2 (ω = Δt_n/Δt_{n−1}); BDF1 for the first step or when chosen.
  double a0 = 1.0, a1 = -1.0, a2 = 0.0;
  if (second) {
    const double omega = dt / state_.previousDt;
    a0 = (1 + 2 * omega) / (1 + omega);
    a1 = -(1 + omega);
    a2 = omega * omega / (1 + omega);
  }
  TimeLevel level;
  level.alpha = settings_.scheme == TimeScheme::Steady ? 0.0 : a0 / dt;
  level.dt = settings_.scheme == TimeScheme::Steady ? 0.0 : dt;
  if (settings_.linearization == Linearization::SemiImplicit) {
    const double omega = second ? dt / state_.previousDt : 0.0;
    level.advecting = (1 + omega) * state_.velocity - omega * state_.previousVelocity;
    // A state restored from before previousPressure existed has none: no pressure trend then.
    const bool trend = state_.previousPressure.size() == state_.pressure.size();
    level.pressureGuess = trend ? Eigen::VectorXd((1 + omega) * state_.pressure -
                                                  omega * state_.previousPressure)
                                : state_.pressure;
  }
  level.vertices = newVertices;
  level.nodes = space_.nodePositions(newVertices);
  level.time = state_.time + dt;
  const Eigen::Matrix3Xd vertexVelocity =
      (a0 * newVertices + a1 * state_.vertices + a2 * state_.previousVertices) / dt;
  level.meshVelocity = space_.extendToNodes(vertexVelocity);
  level.history = settings_.scheme == TimeScheme::Steady
                      ? Eigen::Matrix3Xd::Zero(3, space_.nodeCount())
                      : Eigen::Matrix3Xd((a1 * state_.velocity + a2 * state_.previousVelocity) / dt);
  return level;
}

// Lumped outlet models take the previous step's outflow (explicit in Q, stated in the header).
void NavierStokesSolver::advanceWindkessels(double dt) {
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b) {
    const auto& c = settings_.boundaries[b];
    if (c.kind == BoundaryCondition::Kind::Windkessel)
      state_.windkessel[b] += dt / c.compliance *
                              (state_.outletFlow[b] -
                               (state_.windkessel[b] - c.referencePressure) / c.distalResistance);
  }
}

void NavierStokesSolver::applyDirichlet(const Eigen::VectorXd& fixed, const Eigen::VectorXd& x,
                                        Eigen::VectorXd& residual, bool withJacobian) {
  // Over ranks the partial matrices are summed: rank 0 alone contributes the identity row.
  const double diagonal = rank_ == 0 ? 1.0 : 0.0;
  if (withJacobian && blocks_) {
    fixedRows_.clear();
    rawRows_.clear();
  }
  for (int row = 0; row < unknownCount(); ++row) {
    if (std::isnan(fixed[row])) continue;
    residual[row] = x[row] - fixed[row];
    if (!withJacobian) continue;
    if (blocks_) {
      // The raw row is kept for the wall forces of a linear step (solve()).
      fixedRows_.push_back(row);
      blocks_->appendRow(row, rawRows_);
      blocks_->setIdentityRow(row, diagonal);
      continue;
    }
    const auto& start = jacobian_->pattern().rowStart;
    const auto& columns = jacobian_->pattern().columns;
    double* values = jacobian_->values().data();
    for (int k = start[row]; k < start[row + 1]; ++k) values[k] = columns[k] == row ? diagonal : 0.0;
  }
}

void NavierStokesSolver::assemble(const TimeLevel& level, const Eigen::VectorXd& x,
                                  Eigen::VectorXd& residual, bool withJacobian) {
  residual.setZero(unknownCount());
  if (withJacobian) {
    if (blocks_) blocks_->setZero();
    else jacobian_->setZero();
  }
  AssemblyInput input;
  input.vertices = &level.vertices;
  input.meshVelocity = &level.meshVelocity;
  input.history = &level.history;
  input.advecting = level.advecting.size() > 0 ? &level.advecting : nullptr;
  input.x = &x;
  auto& k = input.coefficients;
  k.density = settings_.density;
  k.viscosity = settings_.viscosity;
  k.alpha = level.alpha;
  k.timeStep = level.dt;
  k.convection = settings_.model == FlowModel::NavierStokes;
  k.newton = settings_.linearization == Linearization::Newton;
  input.step = state_.step + 1;
  if (withJacobian && blocks_) cells_->add(input, residual, *blocks_);
  else cells_->add(input, residual, withJacobian ? jacobian_.get() : nullptr);
  // Every rank gets the full residual; the Jacobian stays partial (summed by PETSc).
  if (ranks_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, residual.data(), static_cast<int>(residual.size()), MPI_DOUBLE,
                  MPI_SUM, PETSC_COMM_WORLD);
  addBoundaryTractions(level, residual);
}

} // namespace systole::fluid::ns
