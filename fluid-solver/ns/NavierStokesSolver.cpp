#include "fluid-solver/ns/NavierStokesSolver.hpp"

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

constexpr double kFree = std::numeric_limits<double>::quiet_NaN();

} // namespace

NavierStokesSolver::NavierStokesSolver(FluidMesh mesh, NavierStokesSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)), dim_(mesh_.dim), space_(mesh_) {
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
  std::vector<std::vector<int>> rows(unknownCount());
  for (int node = 0; node < nodes; ++node) {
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
  jacobian_ = std::make_unique<fem::SparseMatrix>(std::move(pattern));
  buildCellSlots();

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
    // pressure–pressure term), since the distributed solver takes options only.
    const std::string options =
        settings_.linear.kind == LinearSolverKind::Direct
            ? "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
            : "-ksp_type fgmres -ksp_gmres_restart 200 -pc_type fieldsplit "
              "-pc_fieldsplit_detect_saddle_point -pc_fieldsplit_type schur "
              "-pc_fieldsplit_schur_fact_type upper -pc_fieldsplit_schur_precondition selfp "
              "-fieldsplit_0_ksp_type preonly -fieldsplit_0_pc_type hypre "
              "-fieldsplit_1_ksp_type preonly -fieldsplit_1_pc_type hypre";
    distributedSolver_ = std::make_unique<fem::DistributedPetscSolver>(
        options + (settings_.linear.extraOptions.empty() ? "" : " " + settings_.linear.extraOptions),
        settings_.linear.relativeTolerance);
  }

  state_.vertices = mesh_.points;
  state_.previousVertices = mesh_.points;
  state_.velocity = Eigen::Matrix3Xd::Zero(3, nodes);
  state_.previousVelocity = state_.velocity;
  state_.pressure = Eigen::VectorXd::Zero(mesh_.vertexCount());
  state_.outletFlow.assign(settings_.boundaries.size(), 0.0);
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
    const double volume = edges.topLeftCorner(dim_, dim_).determinant();
    if (!(volume > 0.0))
      throw DataError("fluid mesh: cell " + std::to_string(c) + " is inverted (volume " +
                      std::to_string(volume) + ") at step " + std::to_string(state_.step + 1) +
                      "; the wall displacement is too large for the mesh motion");
  }
}

Eigen::VectorXd NavierStokesSolver::packState() const {
  const int nodes = space_.nodeCount();
  Eigen::VectorXd x(unknownCount());
  for (int i = 0; i < dim_; ++i) x.segment(i * nodes, nodes) = state_.velocity.row(i).transpose();
  x.tail(mesh_.vertexCount()) = state_.pressure;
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
  // Lumped outlet models take the previous step's outflow (explicit in Q, stated in the header).
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b) {
    const auto& c = settings_.boundaries[b];
    if (c.kind == BoundaryCondition::Kind::Windkessel)
      state_.windkessel[b] += dt / c.compliance *
                              (state_.outletFlow[b] -
                               (state_.windkessel[b] - c.referencePressure) / c.distalResistance);
  }
  state_.previousVelocity = state_.velocity;
  state_.previousVertices = state_.vertices;
  state_.vertices = newVertices;
  StepReport report;
  try {
    report = solve(level);
  } catch (...) {
    state_ = before;
    throw;
  }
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
  Eigen::VectorXd x = packState();
  const Eigen::VectorXd fixed = dirichletValues(level);
  const bool linear = settings_.model == FlowModel::Stokes;
  const int velocities = dim_ * space_.nodeCount();
  const int pressures = mesh_.vertexCount();
  Eigen::VectorXd residual, raw, update;
  assemble(level, x, residual, jacobian_.get());
  applyDirichlet(fixed, x, residual, jacobian_.get());
  const double initialResidual = residual.lpNorm<Eigen::Infinity>();
  for (int iteration = 1;; ++iteration) {
    // Later Newton iterations of a step change the matrix little: the field split keeps the
    // first iteration's preconditioner (its setup is a large share of a 3D solve).
    report.linearIterations += linearSolve(-residual, update, iteration > 1);
    x += update;
    report.nonlinearIterations = iteration;
    // The residual without boundary rows is kept for the wall forces; with them, for convergence.
    assemble(level, x, raw, nullptr);
    residual = raw;
    applyDirichlet(fixed, x, residual, nullptr);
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
    if (linear || smallUpdate || smallResidual || (du == 0 && dp == 0)) break;
    if (!std::isfinite(du) || iteration >= settings_.maxNonlinearIterations)
      throw DataError("fluid step " + std::to_string(state_.step + 1) + " (t = " +
                      std::to_string(level.time) + " s): nonlinear iteration did not converge in " +
                      std::to_string(iteration) + " iterations (velocity update " +
                      std::to_string(du) + "); reduce the time step or raise "
                      "max-nonlinear-iterations");
    assemble(level, x, residual, jacobian_.get());
    applyDirichlet(fixed, x, residual, jacobian_.get());
  }
  unpackState(x);
  lastResidual_ = raw;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

int NavierStokesSolver::linearSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                                    bool reusePreconditioner) {
  if (linearSolver_) return linearSolver_->solve(*jacobian_, rhs, x, reusePreconditioner);
  distributedSolver_->setOperator(*jacobian_);
  distributedSolver_->solve(rhs, x);
  return std::max(1, distributedSolver_->lastIterations());
}

void NavierStokesSolver::applyDirichlet(const Eigen::VectorXd& fixed, const Eigen::VectorXd& x,
                                        Eigen::VectorXd& residual, fem::SparseMatrix* jacobian) const {
  const auto& start = jacobian_->pattern().rowStart;
  const auto& columns = jacobian_->pattern().columns;
  // Over ranks the partial matrices are summed: rank 0 alone contributes the identity row.
  const double diagonal = rank_ == 0 ? 1.0 : 0.0;
  for (int row = 0; row < unknownCount(); ++row) {
    if (std::isnan(fixed[row])) continue;
    residual[row] = x[row] - fixed[row];
    if (!jacobian) continue;
    double* values = jacobian->values().data();
    for (int k = start[row]; k < start[row + 1]; ++k) values[k] = columns[k] == row ? diagonal : 0.0;
  }
}

void NavierStokesSolver::buildCellSlots() {
  const int nodes = space_.nodeCount(), n2 = space_.cellNodeCount(), n1 = dim_ + 1;
  const int size = dim_ * n2 + n1, representatives = n2 + n1;
  const auto& start = jacobian_->pattern().rowStart;
  const auto& columns = jacobian_->pattern().columns;
  cellSlots_.assign(static_cast<std::size_t>(mesh_.cellCount()) * representatives * size, 0);
  std::vector<int> global(size);
  for (int c = 0; c < mesh_.cellCount(); ++c) {
    const auto& cellNodes = space_.cellNodes()[c];
    for (int i = 0; i < dim_; ++i)
      for (int a = 0; a < n2; ++a) global[i * n2 + a] = i * nodes + cellNodes[a];
    for (int b = 0; b < n1; ++b) global[dim_ * n2 + b] = dim_ * nodes + cellNodes[b];
    int* slots = cellSlots_.data() + static_cast<std::size_t>(c) * representatives * size;
    for (int rep = 0; rep < representatives; ++rep) {
      const int row = global[rep < n2 ? rep : dim_ * n2 + rep - n2];
      const auto begin = columns.begin() + start[row], end = columns.begin() + start[row + 1];
      for (int s = 0; s < size; ++s) {
        const auto found = std::lower_bound(begin, end, global[s]);
        if (found == end || *found != global[s])
          throw Error("fluid: sparsity pattern misses a cell coupling (internal error)");
        slots[rep * size + s] = static_cast<int>(found - begin);
      }
    }
  }
}

void NavierStokesSolver::assemble(const TimeLevel& level, const Eigen::VectorXd& x,
                                  Eigen::VectorXd& residual, fem::SparseMatrix* jacobian) const {
  residual.setZero(unknownCount());
  if (jacobian) jacobian->setZero();
  if (dim_ == 2) assembleCells(kernel2_, level, x, residual, jacobian);
  else assembleCells(kernel3_, level, x, residual, jacobian);
  // Every rank gets the full residual; the Jacobian stays partial (summed by PETSc).
  if (ranks_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, residual.data(), static_cast<int>(residual.size()), MPI_DOUBLE,
                  MPI_SUM, PETSC_COMM_WORLD);
  addBoundaryTractions(level, residual);
}

template <int Dim>
void NavierStokesSolver::assembleCells(const TaylorHoodKernel<Dim>& kernel, const TimeLevel& level,
                                       const Eigen::VectorXd& x, Eigen::VectorXd& residual,
                                       fem::SparseMatrix* jacobian) const {
  using Kernel = TaylorHoodKernel<Dim>;
  constexpr int n2 = Kernel::kVelocityNodes, n1 = Kernel::kPressureNodes, size = Kernel::kSize;
  const int nodes = space_.nodeCount();
  KernelCoefficients k;
  k.density = settings_.density;
  k.viscosity = settings_.viscosity;
  k.alpha = level.alpha;
  k.convection = settings_.model == FlowModel::NavierStokes;
  k.newton = settings_.linearization == Linearization::Newton;
  typename Kernel::LocalVector localResidual;
  typename Kernel::LocalMatrix localJacobian;
  typename Kernel::NodeValues u, w, h;
  typename Kernel::Corners corners;
  typename Kernel::Pressures p;
  std::array<int, size> global{};
  const int* rowStart = jacobian ? jacobian->pattern().rowStart.data() : nullptr;
  double* values = jacobian ? jacobian->values().data() : nullptr;
  for (int c : ownedCells_) {
    const auto& cellNodes = space_.cellNodes()[c];
    for (int a = 0; a < n2; ++a) {
      const int node = cellNodes[a];
      for (int i = 0; i < Dim; ++i) {
        u(a, i) = x[i * nodes + node];
        w(a, i) = level.meshVelocity(i, node);
        h(a, i) = level.history(i, node);
        global[i * n2 + a] = i * nodes + node;
      }
    }
    for (int b = 0; b < n1; ++b) {
      corners.col(b) = level.vertices.col(cellNodes[b]).template head<Dim>();
      p[b] = x[Dim * nodes + cellNodes[b]];
      global[Dim * n2 + b] = Dim * nodes + cellNodes[b];
    }
    const double volume = kernel.evaluate(corners, u, w, h, p, k, localResidual,
                                          jacobian ? &localJacobian : nullptr);
    if (!(volume > 0))
      throw DataError("fluid mesh: cell " + std::to_string(c) + " is inverted at step " +
                      std::to_string(state_.step + 1));
    for (int r = 0; r < size; ++r) residual[global[r]] += localResidual[r];
    if (!jacobian) continue;
    const int* slots = cellSlots_.data() + static_cast<std::size_t>(c) * (n2 + n1) * size;
    for (int r = 0; r < size; ++r) {
      const int rep = r < Dim * n2 ? r % n2 : n2 + r - Dim * n2;
      double* row = values + rowStart[global[r]];
      const int* rowSlots = slots + rep * size;
      for (int s = 0; s < size; ++s) row[rowSlots[s]] += localJacobian(r, s);
    }
  }
}

Eigen::Vector3d NavierStokesSolver::facetNormal(const std::array<int, 3>& facet,
                                                const Eigen::Matrix3Xd& vertices, int opposite,
                                                double& measure) const {
  Eigen::Vector3d normal;
  if (dim_ == 2) {
    const Eigen::Vector3d t = vertices.col(facet[1]) - vertices.col(facet[0]);
    normal = Eigen::Vector3d(t.y(), -t.x(), 0.0);
    measure = t.norm();
  } else {
    normal = (vertices.col(facet[1]) - vertices.col(facet[0]))
                 .cross(vertices.col(facet[2]) - vertices.col(facet[0]));
    measure = 0.5 * normal.norm();
  }
  normal.normalize();
  if (normal.dot(vertices.col(opposite) - vertices.col(facet[0])) > 0) normal = -normal;
  return normal;
}

// Exact integrals of the P2 functions over a straight facet, per unit measure: vertex functions
// 1/6 and the midpoint 2/3 on a segment; 0 and 1/3 on a triangle.
static double facetShapeIntegral(int dim, int local) {
  if (dim == 2) return local < 2 ? 1.0 / 6.0 : 2.0 / 3.0;
  return local < 3 ? 0.0 : 1.0 / 3.0;
}

void NavierStokesSolver::addBoundaryTractions(const TimeLevel& level,
                                              Eigen::VectorXd& residual) const {
  const int nodes = space_.nodeCount();
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b) {
    const auto& c = settings_.boundaries[b];
    if (!c.isNatural()) continue;
    double pressure = 0.0;
    switch (c.kind) {
    case BoundaryCondition::Kind::PressureInlet:
    case BoundaryCondition::Kind::PressureOutlet: pressure = c.time(level.time); break;
    case BoundaryCondition::Kind::Resistance:
      pressure = c.referencePressure + c.resistance * state_.outletFlow[b];
      break;
    case BoundaryCondition::Kind::Windkessel:
      pressure = state_.windkessel[b] + c.resistance * state_.outletFlow[b];
      break;
    default: break;
    }
    if (pressure == 0.0) continue;
    const auto& facets = mesh_.boundary(c.group);
    const auto& facetNodes = space_.facetNodes(c.group);
    const auto& opposite = facetOpposite_.at(c.group);
    for (std::size_t f = 0; f < facets.size(); ++f) {
      double measure;
      const Eigen::Vector3d n = facetNormal(facets[f], level.vertices, opposite[f], measure);
      for (int a = 0; a < space_.facetNodeCount(); ++a) {
        const double weight = measure * facetShapeIntegral(dim_, a);
        for (int i = 0; i < dim_; ++i) residual[i * nodes + facetNodes[f][a]] += pressure * n[i] * weight;
      }
    }
  }
}

Eigen::Vector3d NavierStokesSolver::groupNormal(const std::string& group) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto& facets = mesh_.boundary(group);
  const auto found = facetOpposite_.find(group);
  if (found == facetOpposite_.end())
    throw ConfigError("fluid: group '" + group + "' has no boundary condition");
  for (std::size_t f = 0; f < facets.size(); ++f) {
    double measure = 0.0;
    const Eigen::Vector3d n = facetNormal(facets[f], state_.vertices, found->second[f], measure);
    sum += n * measure;
  }
  return sum.normalized();
}

Eigen::VectorXd NavierStokesSolver::dirichletValues(const TimeLevel& level) const {
  const int nodes = space_.nodeCount();
  Eigen::VectorXd fixed = Eigen::VectorXd::Constant(unknownCount(), kFree);
  using Kind = BoundaryCondition::Kind;
  auto normalAt = [&](const std::string& group) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const auto& facets = mesh_.boundary(group);
    const auto& opposite = facetOpposite_.at(group);
    for (std::size_t f = 0; f < facets.size(); ++f) {
      double measure;
      const Eigen::Vector3d n = facetNormal(facets[f], level.vertices, opposite[f], measure);
      sum += measure * n;
    }
    return Eigen::Vector3d(sum.normalized());
  };
  // Symmetry first, then inlets, then walls: a node shared with a wall sticks to the wall.
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::Symmetry) continue;
    const Eigen::Vector3d n = normalAt(c.group);
    int axis;
    if (n.cwiseAbs().maxCoeff(&axis) < 1.0 - 1e-8)
      throw ConfigError("boundary '" + c.group + "': symmetry planes must be normal to x, y or z "
                        "(normal found: " + std::to_string(n.x()) + ", " + std::to_string(n.y()) +
                        ", " + std::to_string(n.z()) + ")");
    for (int node : space_.groupNodes(c.group))
      fixed[axis * nodes + node] = level.meshVelocity(axis, node);
  }
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::VelocityInlet) continue;
    const Eigen::Vector3d n = normalAt(c.group);
    const std::vector<int> groupNodes = space_.groupNodes(c.group);
    const double scale = c.peakVelocity * c.time(level.time);
    std::vector<double> profile(groupNodes.size(), 1.0);
    if (c.profile == BoundaryCondition::Profile::Parabolic) {
      const auto& facets = mesh_.boundary(c.group);
      if (dim_ == 2) {
        const Eigen::Vector3d t(-n.y(), n.x(), 0.0);
        double lo = std::numeric_limits<double>::max(), hi = -lo;
        for (int node : groupNodes) {
          lo = std::min(lo, t.dot(level.nodes.col(node)));
          hi = std::max(hi, t.dot(level.nodes.col(node)));
        }
        const double width = hi - lo;
        for (std::size_t k = 0; k < groupNodes.size(); ++k) {
          const double s = t.dot(level.nodes.col(groupNodes[k])) - lo;
          profile[k] = 4.0 * s * (width - s) / (width * width);
        }
      } else {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        double area = 0.0;
        for (const auto& facet : facets) {
          const Eigen::Vector3d a = level.vertices.col(facet[0]), b = level.vertices.col(facet[1]),
                                d = level.vertices.col(facet[2]);
          const double facetArea = 0.5 * (b - a).cross(d - a).norm();
          centre += facetArea * (a + b + d) / 3.0;
          area += facetArea;
        }
        centre /= area;
        double radius = 0.0;
        auto radial = [&](int node) {
          const Eigen::Vector3d r = level.nodes.col(node) - centre;
          return (r - r.dot(n) * n).norm();
        };
        for (int node : groupNodes) radius = std::max(radius, radial(node));
        for (std::size_t k = 0; k < groupNodes.size(); ++k)
          profile[k] = std::max(0.0, 1.0 - std::pow(radial(groupNodes[k]) / radius, 2));
      }
    }
    for (std::size_t k = 0; k < groupNodes.size(); ++k)
      for (int i = 0; i < dim_; ++i)
        fixed[i * nodes + groupNodes[k]] =
            (c.direction.isZero() ? -n[i] : c.direction[i]) * scale * profile[k];
  }
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::Wall) continue;
    for (int node : space_.groupNodes(c.group))
      for (int i = 0; i < dim_; ++i) fixed[i * nodes + node] = level.meshVelocity(i, node);
  }
  // Without a natural boundary the pressure is fixed only up to a constant: pin one vertex.
  if (pinPressure_) fixed[dim_ * nodes] = 0.0;
  return fixed;
}

static std::vector<int> unionOfNodes(const P2Space& space, const std::vector<std::string>& groups) {
  std::set<int> nodes;
  for (const auto& group : groups)
    for (int node : space.groupNodes(group)) nodes.insert(node);
  return {nodes.begin(), nodes.end()};
}

Eigen::Vector3d NavierStokesSolver::force(const std::vector<std::string>& groups) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (lastResidual_.size() == 0) return total;
  const int nodes = space_.nodeCount();
  for (int node : unionOfNodes(space_, groups))
    for (int i = 0; i < dim_; ++i) total[i] -= lastResidual_[i * nodes + node];
  return total;
}

Eigen::Matrix3Xd NavierStokesSolver::nodalForces() const {
  const int nodes = space_.nodeCount();
  Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, nodes);
  if (lastResidual_.size() == 0) return forces;
  for (int i = 0; i < dim_; ++i) forces.row(i) = -lastResidual_.segment(i * nodes, nodes).transpose();
  return forces;
}

Eigen::Vector3d NavierStokesSolver::moment(const std::vector<std::string>& groups,
                                           const Eigen::Vector3d& centre) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (lastResidual_.size() == 0) return total;
  const int nodes = space_.nodeCount();
  const Eigen::Matrix3Xd positions = space_.nodePositions(state_.vertices);
  for (int node : unionOfNodes(space_, groups)) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int i = 0; i < dim_; ++i) f[i] = -lastResidual_[i * nodes + node];
    total += (positions.col(node) - centre).cross(f);
  }
  return total;
}

double NavierStokesSolver::flowRate(const std::string& group) const {
  return flowRate(group, state_.vertices, state_.velocity);
}

double NavierStokesSolver::flowRate(const std::string& group, const Eigen::Matrix3Xd& vertices,
                                    const Eigen::Matrix3Xd& velocity) const {
  const auto& facets = mesh_.boundary(group);
  const auto& facetNodes = space_.facetNodes(group);
  const auto found = facetOpposite_.find(group);
  if (found == facetOpposite_.end())
    throw ConfigError("fluid: group '" + group + "' has no boundary condition");
  double total = 0.0;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    double measure;
    const Eigen::Vector3d n = facetNormal(facets[f], vertices, found->second[f], measure);
    for (int a = 0; a < space_.facetNodeCount(); ++a)
      total += measure * facetShapeIntegral(dim_, a) * n.dot(velocity.col(facetNodes[f][a]));
  }
  return total;
}

bool NavierStokesSolver::locate(const Eigen::Vector3d& point, int& found,
                                Eigen::Vector4d& lambda) const {
  for (int c = 0; c < mesh_.cellCount(); ++c) {
    const auto& cell = mesh_.cells[c];
    Eigen::Matrix3d edges = Eigen::Matrix3d::Identity();
    for (int k = 0; k < dim_; ++k)
      edges.col(k) = state_.vertices.col(cell[k + 1]) - state_.vertices.col(cell[0]);
    const Eigen::Vector3d local = edges.inverse() * (point - state_.vertices.col(cell[0]));
    lambda.setZero();
    lambda[0] = 1.0;
    for (int k = 0; k < dim_; ++k) {
      lambda[k + 1] = local[k];
      lambda[0] -= local[k];
    }
    if (lambda.head(dim_ + 1).minCoeff() >= -1e-10) {
      found = c;
      return true;
    }
  }
  return false;
}

std::optional<Eigen::Vector3d> NavierStokesSolver::velocityAt(const Eigen::Vector3d& point) const {
  int cell;
  Eigen::Vector4d lambda;
  if (!locate(point, cell, lambda)) return std::nullopt;
  Eigen::VectorXd values;
  p2Shape(dim_, lambda.head(dim_ + 1), values, nullptr);
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (int a = 0; a < space_.cellNodeCount(); ++a)
    u += values[a] * state_.velocity.col(space_.cellNodes()[cell][a]);
  return u;
}

std::optional<double> NavierStokesSolver::pressureAt(const Eigen::Vector3d& point) const {
  int cell;
  Eigen::Vector4d lambda;
  if (!locate(point, cell, lambda)) return std::nullopt;
  double p = 0.0;
  for (int b = 0; b <= dim_; ++b) p += lambda[b] * state_.pressure[mesh_.cells[cell][b]];
  return p;
}

} // namespace systole::fluid::ns
