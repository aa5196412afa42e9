#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include "fluid-solver/ns/BlockMatrix.hpp"
#include "fluid-solver/ns/CellAssembly.hpp"

#include "common/Error.hpp"
#include "common/fem/DistributedPetscSolver.hpp"
#include "common/fem/Mesh.hpp"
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

} // namespace

NavierStokesSolver::NavierStokesSolver(FluidMesh mesh, NavierStokesSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)), dim_(mesh_.dim),
      space_(mesh_, settings_.element == FlowElement::StabilizedP1 ? 1 : 2) {
  const bool p1 = settings_.element == FlowElement::StabilizedP1;
  // The P1 kernel's Jacobian freezes the convecting velocity and τ (StabilizedP1Kernel.hpp).
  if (p1 && settings_.linearization == Linearization::Newton)
    throw ConfigError("fluid: linearization newton is not available with element p1p1; use "
                      "semi-implicit or picard");
  // ILU needs the pressure diagonal that only the stabilized element has.
  if (!p1 && settings_.linear.kind == LinearSolverKind::Ilu)
    throw ConfigError("fluid: linear-solver ilu needs element p1p1 (Taylor-Hood has a zero "
                      "pressure block); use fieldsplit or direct");
  // Every named group must exist; the opposite vertex of each boundary facet orients its normal.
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
  pinPressure_ = std::none_of(settings_.boundaries.begin(), settings_.boundaries.end(),
                              [](const BoundaryCondition& c) { return c.isNatural(); });

  // The sparsity pattern: all unknowns of a cell couple.
  const int nodes = space_.nodeCount();
  std::vector<std::set<int>> nodeNeighbours(nodes);
  for (const auto& cell : space_.cellNodes())
    for (int a = 0; a < space_.cellNodeCount(); ++a)
      for (int b = 0; b < space_.cellNodeCount(); ++b) nodeNeighbours[cell[a]].insert(cell[b]);
  // One rank, P1–P1 with ilu: the Jacobian is assembled node by node (BlockMatrix), no CSR.
  const bool blocked = p1 && fem::worldSize() == 1 && settings_.linear.kind == LinearSolverKind::Ilu;
  if (blocked) {
    std::vector<std::vector<int>> neighbours(nodes);
    for (int node = 0; node < nodes; ++node)
      neighbours[node].assign(nodeNeighbours[node].begin(), nodeNeighbours[node].end());
    blocks_ = std::make_unique<BlockMatrix>(neighbours, dim_ + 1);
  }
  std::vector<std::vector<int>> rows(blocked ? 0 : unknownCount());
  for (int node = 0; node < nodes && !blocked; ++node) {
    std::vector<int> columns;
    for (int j = 0; j < dim_; ++j)
      for (int other : nodeNeighbours[node]) columns.push_back(j * nodes + other);
    for (int other : nodeNeighbours[node])
      if (other < mesh_.vertexCount()) columns.push_back(dim_ * nodes + other);
    for (int i = 0; i < dim_; ++i) rows[i * nodes + node] = columns;
    if (node < mesh_.vertexCount()) {
      std::vector<int> pressureRow;
      for (int j = 0; j < dim_; ++j)
        for (int other : nodeNeighbours[node]) pressureRow.push_back(j * nodes + other);
      for (int other : nodeNeighbours[node])
        if (other < mesh_.vertexCount()) pressureRow.push_back(dim_ * nodes + other);
      rows[dim_ * nodes + node] = pressureRow;
    }
  }
  auto pattern = std::make_shared<fem::SparsityPattern>();
  pattern->rows = unknownCount();
  pattern->rowStart.reserve(rows.size() + 1);
  pattern->rowStart.push_back(0);
  for (auto& row : rows) {
    std::sort(row.begin(), row.end());
    pattern->columns.insert(pattern->columns.end(), row.begin(), row.end());
    pattern->rowStart.push_back(static_cast<int>(pattern->columns.size()));
  }
  if (!blocked) jacobian_ = std::make_unique<fem::SparseMatrix>(pattern);

  rank_ = fem::worldRank();
  ranks_ = fem::worldSize();
  if (ranks_ == 1) {
    ownedCells_.resize(mesh_.cellCount());
    for (int c = 0; c < mesh_.cellCount(); ++c) ownedCells_[c] = c;
    linearSolver_ = std::make_unique<PetscLinearSolver>(settings_.linear, dim_ * nodes);
  } else {
    // The partitioner works on a fem::Mesh: the same vertices and cells, one block.
    fem::Mesh cells;
    cells.dimension = dim_;
    cells.coordinates.assign(mesh_.points.data(), mesh_.points.data() + 3 * mesh_.vertexCount());
    cells.nodeTags.resize(mesh_.vertexCount());
    fem::CellBlock block;
    block.type = dim_ == 2 ? fem::CellType::Tri3 : fem::CellType::Tet4;
    for (int c = 0; c < mesh_.cellCount(); ++c) {
      for (int k = 0; k <= dim_; ++k) block.nodes.push_back(mesh_.cells[c][k]);
      block.tags.push_back(static_cast<std::size_t>(c) + 1);
    }
    cells.cells.push_back(std::move(block));
    const auto owner = fem::partitionCells(cells, ranks_).front();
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

  if (dim_ == 2 && settings_.initialVelocity.z() != 0.0)
    throw ConfigError(mesh_.source + ": initial velocity has z = " +
                      std::to_string(settings_.initialVelocity.z()) + " on a 2D mesh; give "
                      "initial: {velocity: [ux, uy, 0]}");
  state_.vertices = mesh_.points;
  state_.previousVertices = mesh_.points;
  state_.velocity = settings_.initialVelocity.replicate(1, nodes);
  state_.previousVelocity = state_.velocity;
  state_.pressure = Eigen::VectorXd::Constant(mesh_.vertexCount(), settings_.initialPressure);
  state_.previousPressure = state_.pressure;
  // Lumped outlets take the previous step's outflow: before the first step, the initial field's.
  state_.outletFlow.assign(settings_.boundaries.size(), 0.0);
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b)
    if (settings_.boundaries[b].isNatural())
      state_.outletFlow[b] = flowRate(settings_.boundaries[b].group);
  cells_ = CellAssembly::create(settings_.element, space_, *pattern, ownedCells_, blocks_.get());
  state_.windkessel.resize(settings_.boundaries.size());
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b)
    state_.windkessel[b] = settings_.boundaries[b].referencePressure;
  checkCells(state_.vertices);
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
  // Lumped outlet models take the previous step's outflow (explicit in Q, stated in the header).
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b) {
    const auto& c = settings_.boundaries[b];
    if (c.kind == BoundaryCondition::Kind::Windkessel)
      state_.windkessel[b] += dt / c.compliance *
                              (state_.outletFlow[b] -
                               (state_.windkessel[b] - c.referencePressure) / c.distalResistance);
  }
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

StepReport NavierStokesSolver::solve(const TimeLevel& level) {
  const auto start = std::chrono::steady_clock::now();
  StepReport report;
  Eigen::VectorXd x = level.guess.size() > 0 ? level.guess : packState();
  const Eigen::VectorXd fixed = dirichletValues(level);
  // Semi-implicit steps are linear (the convecting velocity is given); a steady solve has no
  // earlier levels to extrapolate from and iterates as Picard.
  const bool linear = settings_.model == FlowModel::Stokes || level.advecting.size() > 0;
  const int velocities = dim_ * space_.nodeCount();
  const int pressures = mesh_.vertexCount();
  Eigen::VectorXd residual, raw, update;
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  auto mark = std::chrono::steady_clock::now();
  assemble(level, x, residual, true);
  report.assemblySeconds += since(mark);
  // A linear step's residual after the solve is R(x) + K δ exactly: kept from the raw (before
  // boundary rows) residual and matrix instead of assembling again (one rank: over several the
  // matrix is partial).
  const bool byLinearity = linear && ranks_ == 1;
  if (byLinearity) {
    raw = residual;
    // The blocked matrix keeps only its Dirichlet rows' raw values (applyDirichlet).
    if (!blocks_) rawMatrix_ = *jacobian_;
  }
  applyDirichlet(fixed, x, residual, true);
  const double initialResidual = residual.lpNorm<Eigen::Infinity>();
  const int factorizations = linearSolver_ ? linearSolver_->factorizations() : 0;
  const bool lagged = linearSolver_ && settings_.linear.kind == LinearSolverKind::LaggedLu;
  // Newton with a direct or lagged LU knows how well each linear solve went (stop test below).
  const bool predict = !linear && settings_.linearization == Linearization::Newton &&
                       linearSolver_ && (settings_.linear.kind == LinearSolverKind::Direct ||
                                         settings_.linear.kind == LinearSolverKind::LaggedLu);
  double lastDu = 0.0, lastDp = 0.0; // the previous iteration's updates
  for (int iteration = 1;; ++iteration) {
    // A semi-implicit step starts its Krylov solve from the extrapolated state (the convecting
    // velocity and the pressure trend) instead of the last one: the same tolerance, relative to
    // the right-hand side, is then reached in 6–8 % fewer ILU iterations (bench/fluid: 29.9 →
    // 28.3 per step at 35 000 tets).
    Eigen::VectorXd guess;
    if (linear && level.advecting.size() > 0 && linearSolver_) {
      guess.resize(x.size());
      const int nodes = space_.nodeCount();
      for (int i = 0; i < dim_; ++i)
        for (int a = 0; a < nodes; ++a) guess[i * nodes + a] = level.advecting(i, a) - x[i * nodes + a];
      guess.tail(pressures) = level.pressureGuess - x.tail(pressures);
      for (int row = 0; row < unknownCount(); ++row)
        if (!std::isnan(fixed[row])) guess[row] = fixed[row] - x[row]; // the identity rows
    }
    // Lagged LU inside Newton: loose at first (Newton corrects it), tighter later, where what a
    // solve leaves decides whether the stop test below can end the iteration.
    if (lagged)
      linearSolver_->setRelativeTolerance(linear           ? 0.0
                                          : iteration == 1 ? settings_.linear.newtonTolerance
                                                           : 1e-1 * settings_.linear.newtonTolerance);
    // Later Newton iterations of a step change the matrix little: the field split keeps the
    // first iteration's preconditioner (its setup is a large share of a 3D solve).
    report.linearIterations +=
        linearSolve(-residual, update, iteration > 1, guess.size() > 0 ? &guess : nullptr);
    if (linearSolver_) {
      const auto& timing = linearSolver_->lastTiming();
      report.matrixSeconds += timing.matrix;
      report.preconditionerSeconds += timing.preconditioner;
      report.krylovSeconds += timing.krylov;
    }
    x += update;
    report.nonlinearIterations = iteration;
    if (byLinearity) {
      Eigen::VectorXd product;
      if (blocks_) {
        blocks_->multiply(update, product);
        const double* row = rawRows_.data();
        for (const int r : fixedRows_) product[r] = blocks_->savedRowProduct(r, row, update);
      } else {
        rawMatrix_->multiply(update, product);
      }
      raw += product;
      break;
    }
    // The residual without boundary rows is kept for the wall forces; with them, for convergence.
    mark = std::chrono::steady_clock::now();
    assemble(level, x, raw, false);
    report.assemblySeconds += since(mark);
    residual = raw;
    applyDirichlet(fixed, x, residual, false);
    const double du = update.head(velocities).lpNorm<Eigen::Infinity>();
    const double dp = update.tail(pressures).lpNorm<Eigen::Infinity>();
    const double u = x.head(velocities).lpNorm<Eigen::Infinity>();
    const double p = x.tail(pressures).lpNorm<Eigen::Infinity>();
    const double tol = settings_.nonlinearTolerance;
    // The pressure is measured against the dynamic pressure too: in a uniform flow it is zero up
    // to roundoff, and roundoff must not count as an unconverged update.
    const double pressureScale = std::max(p, settings_.density * u * u);
    const bool smallUpdate = du <= tol * std::max(u, 1e-300) &&
                             dp <= tol * std::max(pressureScale, 1e-300);
    const bool smallResidual = residual.lpNorm<Eigen::Infinity>() <= tol * initialResidual;
    // The update measures the last iterate's error, not this one's: Newton's next update is
    // about θ² times this one (θ the last contraction) plus what the linear solve left. When
    // that, with a margin of 10, is within the tolerance, the iteration that would only show it
    // is skipped (on the flap's coupling iterations: 1e-13 updates after 1e-9 ones).
    bool predicted = false;
    if (predict && iteration > 1 && lastDu > 0 && lastDp > 0) {
      const double thetaU = du / lastDu, thetaP = dp / lastDp;
      const double left = linearSolver_->lastResidualRatio();
      predicted = thetaU < 0.1 && thetaP < 0.1 &&
                  10 * (thetaU * thetaU + left) * du <= tol * u &&
                  10 * (thetaP * thetaP + left) * dp <= tol * pressureScale;
    }
    lastDu = du;
    lastDp = dp;
    if (linear || smallUpdate || smallResidual || predicted || (du == 0 && dp == 0)) break;
    if (!std::isfinite(du) || iteration >= settings_.maxNonlinearIterations)
      throw DataError("fluid step " + std::to_string(state_.step + 1) + " (t = " +
                      std::to_string(level.time) + " s): nonlinear iteration did not converge in " +
                      std::to_string(iteration) + " iterations (velocity update " +
                      std::to_string(du) + "); reduce the time step or raise "
                      "max-nonlinear-iterations");
    mark = std::chrono::steady_clock::now();
    assemble(level, x, residual, true);
    report.assemblySeconds += since(mark);
    applyDirichlet(fixed, x, residual, true);
  }
  unpackState(x);
  lastResidual_ = raw;
  if (linearSolver_) report.factorizations = linearSolver_->factorizations() - factorizations;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

int NavierStokesSolver::linearSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                                    bool reusePreconditioner, const Eigen::VectorXd* guess) {
  if (linearSolver_) {
    // ILU is also kept across steps: a step's matrix differs from the last by the change of the
    // convecting velocity and of the mesh, and the old factorization stays a good preconditioner
    // until the Krylov count grows by half over the count right after it was built.
    const bool lagged = settings_.linear.kind == LinearSolverKind::Ilu && setupIterations_ > 0 &&
                        lastIterations_ <= 1.5 * setupIterations_ + 2;
    const bool reuse = reusePreconditioner || lagged;
    lastIterations_ = blocks_ ? linearSolver_->solve(*blocks_, rhs, x, reuse, guess)
                              : linearSolver_->solve(*jacobian_, rhs, x, reuse, guess);
    if (!reuse) setupIterations_ = lastIterations_;
    return lastIterations_;
  }
  distributedSolver_->setOperator(*jacobian_);
  distributedSolver_->solve(rhs, x);
  return std::max(1, distributedSolver_->lastIterations());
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
