#include "fluid-solver/ns/PetscLinearSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscKsp.hpp"
#include "common/fem/PetscMatrix.hpp"
#include "common/fem/PetscSession.hpp"
#include "fluid-solver/ns/BlockMatrix.hpp"

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <string>
#include <vector>

namespace systole::fluid::ns {

using fem::petsc::check;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The PETSc defaults of each kind on one rank (the user's options come after them and win).
std::string kindOptions(const LinearSolverSettings& settings, bool blocked) {
  switch (settings.kind) {
  case LinearSolverKind::Direct: return "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps";
  case LinearSolverKind::LaggedLu:
    return "-ksp_type gmres -ksp_pc_side right -pc_type lu -pc_factor_mat_solver_type mumps";
  case LinearSolverKind::Ilu:
    // Reverse Cuthill–McKee before the factorization: measured 17 instead of 23 iterations per
    // step on the bench pipe (bench/fluid). A BlockMatrix is in that order already
    // (BlockMatrix.hpp): PETSc's own RCM of it gave 31 instead of 24 iterations at 15 000 tets.
    return std::string("-ksp_type gmres -ksp_gmres_restart 100 -pc_type ilu "
                       "-pc_factor_mat_ordering_type ") + (blocked ? "natural" : "rcm");
  case LinearSolverKind::FieldSplit:
    return "-ksp_type fgmres -ksp_gmres_restart 200 -pc_type fieldsplit -pc_fieldsplit_type schur "
           "-pc_fieldsplit_schur_fact_type upper -pc_fieldsplit_schur_precondition selfp "
           "-fieldsplit_u_ksp_type preonly -fieldsplit_u_pc_type hypre "
           "-fieldsplit_p_ksp_type preonly -fieldsplit_p_pc_type hypre";
  }
  return "";
}

// A BlockMatrix whose values live in PETSc's node-blocked matrix (BlockMatrix::useStorage):
// unknown f·nodes + a is PETSc's position(a)·fields + f. (PETSc 3.18's
// MatCreateSeqBAIJWithArrays takes no block size above 1, hence the other way round.)
class BlockedPetscMatrix {
public:
  ~BlockedPetscMatrix() {
    if (blocks_) blocks_->detach(); // before PETSc frees the values
    if (matrix_) MatDestroy(&matrix_);
    if (rhs_) VecDestroy(&rhs_);
    if (solution_) VecDestroy(&solution_);
  }

  Mat assign(BlockMatrix& blocks) {
    if (!matrix_) create(blocks);
    else if (blocks.values() != values_ || blocks.rows() != static_cast<int>(index_.size()))
      throw DataError("fluid linear solver: a different blocked matrix (internal error)");
    // Assembling marks the values as changed (or a new factorization would be skipped).
    check(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    return matrix_;
  }
  Vec rhs() const { return rhs_; }
  Vec solution() const { return solution_; }
  const std::vector<int>& index() const { return index_; }

private:
  void create(BlockMatrix& blocks) {
    const int size = blocks.rows(), fields = blocks.fields();
    const std::vector<PetscInt> rowStart(blocks.rowStart().begin(), blocks.rowStart().end());
    const std::vector<PetscInt> columns(blocks.columns().begin(), blocks.columns().end());
    check(MatCreate(PETSC_COMM_SELF, &matrix_), "MatCreate");
    check(MatSetSizes(matrix_, size, size, size, size), "MatSetSizes");
    check(MatSetType(matrix_, MATSEQBAIJ), "MatSetType");
    check(MatSeqBAIJSetPreallocationCSR(matrix_, fields, rowStart.data(), columns.data(), blocks.values()),
          "MatSeqBAIJSetPreallocationCSR");
    PetscScalar* values;
    check(MatSeqBAIJGetArray(matrix_, &values), "MatSeqBAIJGetArray");
    MatInfo info;
    check(MatGetInfo(matrix_, MAT_LOCAL, &info), "MatGetInfo");
    if (static_cast<std::size_t>(info.nz_used) != blocks.valueCount())
      throw DataError("fluid linear solver: PETSc's blocked matrix has another size (internal error)");
    blocks.useStorage(values);
    check(MatSeqBAIJRestoreArray(matrix_, &values), "MatSeqBAIJRestoreArray");
    blocks_ = &blocks;
    values_ = blocks.values();
    index_.resize(size);
    for (int f = 0; f < fields; ++f)
      for (int a = 0; a < blocks.nodes(); ++a)
        index_[f * blocks.nodes() + a] = blocks.position(a) * fields + f;
    check(MatCreateVecs(matrix_, &solution_, &rhs_), "MatCreateVecs");
  }

  BlockMatrix* blocks_ = nullptr;
  const double* values_ = nullptr;
  Mat matrix_ = nullptr;
  Vec rhs_ = nullptr, solution_ = nullptr;
  std::vector<int> index_; // unknown → PETSc's index
};

} // namespace

std::string distributedSolverOptions(const LinearSolverSettings& settings) {
  const std::string defaults =
      settings.kind == LinearSolverKind::Direct ||
              settings.kind == LinearSolverKind::LaggedLu // a lagged LU on one rank only
          ? "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
      : settings.kind == LinearSolverKind::Ilu
          ? "-ksp_type gmres -ksp_gmres_restart 100 -pc_type bjacobi -sub_pc_type ilu"
          // Over ranks the pressure block is found by its zero diagonal (Taylor–Hood has no
          // pressure–pressure term): the distributed solver takes options only.
          : "-ksp_type fgmres -ksp_gmres_restart 200 -pc_type fieldsplit "
            "-pc_fieldsplit_detect_saddle_point -pc_fieldsplit_type schur "
            "-pc_fieldsplit_schur_fact_type upper -pc_fieldsplit_schur_precondition selfp "
            "-fieldsplit_0_ksp_type preonly -fieldsplit_0_pc_type hypre "
            "-fieldsplit_1_ksp_type preonly -fieldsplit_1_pc_type hypre";
  return settings.extraOptions.empty() ? defaults : defaults + " " + settings.extraOptions;
}

struct PetscLinearSolver::Impl {
  LinearSolverSettings settings;
  int velocityUnknowns = 0;
  std::unique_ptr<fem::petsc::Ksp> ksp; // from the first solve, which knows the matrix
  fem::petsc::SequentialMatrix csr;     // the point-wise matrix, or
  BlockedPetscMatrix blocked;           // the node-blocked one
  bool isBlocked = false;
  Mat matrix = nullptr;                 // the one of the two in use
  int size = -1;
  IS velocity = nullptr, pressure = nullptr;
  Timing timing;
  int factorizations = 0;
  bool refactor = true;          // lagged-lu: the next solve builds a new factorization
  double requestedTolerance = 0; // setRelativeTolerance; 0: the configured one
  double residualRatio = 0;      // of the last solve

  void load(const Eigen::VectorXd& from, Vec to) const {
    fem::petsc::copyIn(from, to, isBlocked ? blocked.index() : std::vector<int>{});
  }
  void store(Vec from, Eigen::VectorXd& to) const {
    fem::petsc::copyOut(from, to, size, isBlocked ? blocked.index() : std::vector<int>{});
  }
  Vec rhs() const { return isBlocked ? blocked.rhs() : csr.rhs(); }
  Vec solution() const { return isBlocked ? blocked.solution() : csr.solution(); }

  void createKsp() {
    ksp = std::make_unique<fem::petsc::Ksp>(PETSC_COMM_SELF, "fluid", kindOptions(settings, isBlocked),
                                            settings.extraOptions, settings.relativeTolerance,
                                            settings.maxIterations);
    if (settings.kind != LinearSolverKind::FieldSplit) return;
    std::vector<PetscInt> u(velocityUnknowns), q(size - velocityUnknowns);
    std::iota(u.begin(), u.end(), 0);
    std::iota(q.begin(), q.end(), velocityUnknowns);
    check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(u.size()), u.data(), PETSC_COPY_VALUES,
                          &velocity),
          "ISCreateGeneral");
    check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(q.size()), q.data(), PETSC_COPY_VALUES,
                          &pressure),
          "ISCreateGeneral");
    PC pc;
    check(KSPGetPC(ksp->get(), &pc), "KSPGetPC");
    check(PCFieldSplitSetIS(pc, "u", velocity), "PCFieldSplitSetIS");
    check(PCFieldSplitSetIS(pc, "p", pressure), "PCFieldSplitSetIS");
  }

  ~Impl() {
    ksp.reset(); // before the blocked matrix hands its values back
    if (velocity) ISDestroy(&velocity);
    if (pressure) ISDestroy(&pressure);
  }
};

PetscLinearSolver::PetscLinearSolver(const LinearSolverSettings& settings, int velocityUnknowns)
    : impl_(std::make_unique<Impl>()) {
  fem::ensurePetsc();
  impl_->settings = settings;
  impl_->velocityUnknowns = velocityUnknowns;
}

PetscLinearSolver::~PetscLinearSolver() = default;

int PetscLinearSolver::solve(const fem::SparseMatrix& csr, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                             bool reusePreconditioner, const Eigen::VectorXd* guess) {
  auto& m = *impl_;
  const bool reuse = reusePreconditioner && m.size >= 0 && m.settings.kind != LinearSolverKind::Direct;
  const auto start = std::chrono::steady_clock::now();
  m.matrix = m.csr.assign(csr);
  m.timing.matrix = secondsSince(start);
  if (!m.ksp) {
    m.size = csr.rows();
    m.createKsp();
  }
  return solveAssembled(rhs, x, reuse, guess);
}

int PetscLinearSolver::solve(BlockMatrix& blocks, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                             bool reusePreconditioner, const Eigen::VectorXd* guess) {
  auto& m = *impl_;
  // The field split's index sets number the unknowns field by field, not node by node.
  if (m.settings.kind != LinearSolverKind::Ilu)
    throw Error("fluid linear solver: a blocked matrix needs linear-solver ilu (internal error)");
  const bool reuse = reusePreconditioner && m.size >= 0;
  const auto start = std::chrono::steady_clock::now();
  m.matrix = m.blocked.assign(blocks);
  m.timing.matrix = secondsSince(start);
  if (!m.ksp) {
    m.size = blocks.rows();
    m.isBlocked = true;
    m.createKsp();
  }
  return solveAssembled(rhs, x, reuse, guess);
}

int PetscLinearSolver::solveAssembled(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                                      const Eigen::VectorXd* guess) {
  auto& m = *impl_;
  m.timing.preconditioner = m.timing.krylov = 0;
  const int maxIterations = m.ksp->maxIterations();
  if (m.settings.kind != LinearSolverKind::LaggedLu) {
    const int iterations = krylovSolve(rhs, x, reuse, guess, maxIterations);
    if (iterations < 0) throwFailure();
    return iterations;
  }
  // Lagged LU: a kept factorization gets twice the allowed iterations before the solve is given
  // up and repeated on a new one; needing more than the allowed refactors next time.
  const int allowed = m.settings.laggedIterations;
  const bool keep = !m.refactor;
  int iterations = krylovSolve(rhs, x, keep, guess, keep ? 2 * allowed : maxIterations);
  int spent = 0;
  if (iterations < 0 && keep) {
    spent = 2 * allowed;
    iterations = krylovSolve(rhs, x, false, guess, maxIterations);
  }
  if (iterations < 0) throwFailure();
  m.refactor = iterations > allowed;
  return spent + iterations;
}

// One KSP solve; the iteration count, or −1 when it diverged or ran out of iterations.
int PetscLinearSolver::krylovSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                                   const Eigen::VectorXd* guess, int maxIterations) {
  auto& m = *impl_;
  const bool direct = m.settings.kind == LinearSolverKind::Direct;
  auto start = std::chrono::steady_clock::now();
  m.ksp->setRelativeTolerance(m.requestedTolerance);
  m.ksp->setOperator(m.matrix, reuse);
  if (!reuse || direct) ++m.factorizations;
  m.timing.preconditioner += secondsSince(start);
  m.load(rhs, m.rhs());
  const bool nonzero = guess && guess->size() == m.size && !direct;
  if (nonzero) m.load(*guess, m.solution());
  else check(VecSet(m.solution(), 0.0), "VecSet");
  start = std::chrono::steady_clock::now();
  const bool converged = m.ksp->solve(m.rhs(), m.solution(), nonzero, maxIterations);
  m.timing.krylov += secondsSince(start);
  if (!converged) return -1;
  m.residualRatio = direct ? 0.0 : m.ksp->residualRatio(); // direct: round-off
  m.store(m.solution(), x);
  return std::max(1, m.ksp->iterations());
}

void PetscLinearSolver::throwFailure() const {
  throw DataError(std::string("fluid linear solve failed: ") + impl_->ksp->reason() +
                  " (try linear-solver: direct, or a smaller time step)");
}

const PetscLinearSolver::Timing& PetscLinearSolver::lastTiming() const { return impl_->timing; }

int PetscLinearSolver::factorizations() const { return impl_->factorizations; }

double PetscLinearSolver::lastResidualRatio() const { return impl_->residualRatio; }

void PetscLinearSolver::setRelativeTolerance(double tolerance) { impl_->requestedTolerance = tolerance; }

} // namespace systole::fluid::ns
