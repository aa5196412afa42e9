#include "fluid-solver/ns/PetscLinearSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"
#include "fluid-solver/ns/BlockMatrix.hpp"

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

namespace systole::fluid::ns {
namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw DataError(std::string("PETSc failed in ") + what + " (error " +
                                 std::to_string(static_cast<int>(code)) + ")");
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int nextPrefixNumber() {
  static int counter = 0;
  return counter++;
}

} // namespace

// One PETSc session per process, shared with the solid solver (common/fem).
void ensurePetscInitialized() { fem::ensurePetsc(); }

struct PetscLinearSolver::Impl {
  LinearSolverSettings settings;
  int velocityUnknowns = 0;
  std::string prefix;
  Mat matrix = nullptr;
  Vec x = nullptr, b = nullptr;
  KSP ksp = nullptr;
  IS velocity = nullptr, pressure = nullptr;
  int size = -1;
  Timing timing;
  int factorizations = 0;
  bool refactor = true; // lagged-lu: the next solve builds a new factorization
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt maxIterations = 0;         // as set up, user options included
  PetscReal configuredTolerance = 0;  // the same
  double requestedTolerance = 0;      // setRelativeTolerance; 0: the configured one
  double residualRatio = 0;           // of the last solve
  // A BlockMatrix whose values live in PETSc's matrix (BlockMatrix::useStorage): unknown
  // f·nodes + a is PETSc's position(a)·fields + f.
  BlockMatrix* userBlocks = nullptr;
  const double* userValues = nullptr;
  int blockNodes = 0, fields = 0;
  std::vector<int> blockIndex; // unknown → PETSc's index

  int petscIndex(int unknown) const { return userBlocks ? blockIndex[unknown] : unknown; }

  void create(const fem::SparseMatrix& csr) {
    size = csr.rows();
    const auto& pattern = csr.pattern();
    std::vector<PetscInt> rows(pattern.rowStart.begin(), pattern.rowStart.end());
    std::vector<PetscInt> columns(pattern.columns.begin(), pattern.columns.end());
    check(MatCreate(PETSC_COMM_SELF, &matrix), "MatCreate");
    check(MatSetSizes(matrix, size, size, size, size), "MatSetSizes");
    check(MatSetType(matrix, MATSEQAIJ), "MatSetType");
    check(MatSeqAIJSetPreallocationCSR(matrix, rows.data(), columns.data(), csr.values().data()),
          "MatSeqAIJSetPreallocationCSR");
    createKsp();
  }

  // The node-blocked matrix: from now on its values live in PETSc's, so the assembly writes
  // PETSc's array directly (no copy per solve). (PETSc 3.18's MatCreateSeqBAIJWithArrays
  // takes no block size above 1, hence the other way round.)
  void create(BlockMatrix& blocks) {
    size = blocks.rows();
    blockNodes = blocks.nodes();
    fields = blocks.fields();
    const std::vector<PetscInt> rowStart(blocks.rowStart().begin(), blocks.rowStart().end());
    const std::vector<PetscInt> columns(blocks.columns().begin(), blocks.columns().end());
    check(MatCreate(PETSC_COMM_SELF, &matrix), "MatCreate");
    check(MatSetSizes(matrix, size, size, size, size), "MatSetSizes");
    check(MatSetType(matrix, MATSEQBAIJ), "MatSetType");
    check(MatSeqBAIJSetPreallocationCSR(matrix, fields, rowStart.data(), columns.data(),
                                        blocks.values()),
          "MatSeqBAIJSetPreallocationCSR");
    PetscScalar* values;
    check(MatSeqBAIJGetArray(matrix, &values), "MatSeqBAIJGetArray");
    MatInfo info;
    check(MatGetInfo(matrix, MAT_LOCAL, &info), "MatGetInfo");
    if (static_cast<std::size_t>(info.nz_used) != blocks.valueCount())
      throw DataError("fluid linear solver: PETSc's blocked matrix has another size (internal error)");
    blocks.useStorage(values);
    check(MatSeqBAIJRestoreArray(matrix, &values), "MatSeqBAIJRestoreArray");
    userBlocks = &blocks;
    userValues = blocks.values();
    blockIndex.resize(size);
    for (int f = 0; f < fields; ++f)
      for (int a = 0; a < blockNodes; ++a)
        blockIndex[f * blockNodes + a] = blocks.position(a) * fields + f;
    createKsp();
  }

  void update(const BlockMatrix& blocks) {
    if (blocks.values() != userValues || blocks.rows() != size)
      throw DataError("fluid linear solver: a different blocked matrix (internal error)");
    // Assembling marks the values as changed (or a new factorization would be skipped).
    check(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  }

  void createKsp() {
    check(MatCreateVecs(matrix, &x, &b), "MatCreateVecs");
    check(KSPCreate(PETSC_COMM_SELF, &ksp), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp, prefix.c_str()), "KSPSetOptionsPrefix");
    std::string options;
    const std::string p = "-" + prefix;
    if (settings.kind == LinearSolverKind::Direct) {
      options = p + "ksp_type preonly " + p + "pc_type lu " + p +
                "pc_factor_mat_solver_type mumps ";
    } else if (settings.kind == LinearSolverKind::LaggedLu) {
      options = p + "ksp_type gmres " + p + "ksp_pc_side right " + p + "pc_type lu " + p +
                "pc_factor_mat_solver_type mumps ";
    } else if (settings.kind == LinearSolverKind::Ilu) {
      // Reverse Cuthill–McKee before the factorization: measured 17 instead of 23 iterations
      // per step on the bench pipe (bench/fluid). A BlockMatrix is in that order already
      // (BlockMatrix.hpp): PETSc's own RCM of it gave 31 instead of 24 iterations at 15 000 tets.
      options = p + "ksp_type gmres " + p + "ksp_gmres_restart 100 " + p + "pc_type ilu " + p +
                "pc_factor_mat_ordering_type " + (userBlocks ? "natural " : "rcm ");
    } else {
      std::vector<PetscInt> u(velocityUnknowns), q(size - velocityUnknowns);
      std::iota(u.begin(), u.end(), 0);
      std::iota(q.begin(), q.end(), velocityUnknowns);
      check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(u.size()), u.data(),
                            PETSC_COPY_VALUES, &velocity), "ISCreateGeneral");
      check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(q.size()), q.data(),
                            PETSC_COPY_VALUES, &pressure), "ISCreateGeneral");
      options = p + "ksp_type fgmres " + p + "ksp_gmres_restart 200 " + p + "pc_type fieldsplit " +
                p + "pc_fieldsplit_type schur " + p + "pc_fieldsplit_schur_fact_type upper " + p +
                "pc_fieldsplit_schur_precondition selfp " + p + "fieldsplit_u_ksp_type preonly " +
                p + "fieldsplit_u_pc_type hypre " + p + "fieldsplit_p_ksp_type preonly " + p +
                "fieldsplit_p_pc_type hypre ";
    }
    // User options come last, so they override the defaults above.
    std::string extra = settings.extraOptions;
    std::string prefixed;
    for (std::size_t i = 0; i < extra.size(); ++i) {
      if (extra[i] == '-' && (i == 0 || extra[i - 1] == ' ')) prefixed += p;
      else prefixed += extra[i];
    }
    check(PetscOptionsInsertString(nullptr, (options + prefixed).c_str()), "options");
    check(KSPSetTolerances(ksp, settings.relativeTolerance, 1e-300, PETSC_DEFAULT,
                           settings.maxIterations), "KSPSetTolerances");
    check(KSPSetFromOptions(ksp), "KSPSetFromOptions");
    PetscReal atol, dtol;
    check(KSPGetTolerances(ksp, &configuredTolerance, &atol, &dtol, &maxIterations),
          "KSPGetTolerances");
    if (settings.kind == LinearSolverKind::FieldSplit) {
      PC pc;
      check(KSPGetPC(ksp, &pc), "KSPGetPC");
      check(PCFieldSplitSetIS(pc, "u", velocity), "PCFieldSplitSetIS");
      check(PCFieldSplitSetIS(pc, "p", pressure), "PCFieldSplitSetIS");
    }
  }

  // The matrix was preallocated from this very CSR pattern (sorted columns, every entry stored),
  // so PETSc's value array has the same layout: copy it instead of inserting row by row.
  void update(const fem::SparseMatrix& csr) {
    MatInfo info;
    check(MatGetInfo(matrix, MAT_LOCAL, &info), "MatGetInfo");
    if (static_cast<std::size_t>(info.nz_used) != csr.values().size())
      throw DataError("fluid linear solver: the matrix pattern changed (internal error)");
    PetscScalar* values;
    check(MatSeqAIJGetArray(matrix, &values), "MatSeqAIJGetArray");
    std::copy(csr.values().begin(), csr.values().end(), values);
    check(MatSeqAIJRestoreArray(matrix, &values), "MatSeqAIJRestoreArray");
  }

  ~Impl() {
    if (userBlocks) userBlocks->detach(); // before PETSc frees the values
    if (ksp) KSPDestroy(&ksp);
    if (matrix) MatDestroy(&matrix);
    if (x) VecDestroy(&x);
    if (b) VecDestroy(&b);
    if (velocity) ISDestroy(&velocity);
    if (pressure) ISDestroy(&pressure);
  }
};

PetscLinearSolver::PetscLinearSolver(const LinearSolverSettings& settings, int velocityUnknowns)
    : impl_(std::make_unique<Impl>()) {
  ensurePetscInitialized();
  impl_->settings = settings;
  impl_->velocityUnknowns = velocityUnknowns;
  impl_->prefix = "fluid" + std::to_string(nextPrefixNumber()) + "_";
}

PetscLinearSolver::~PetscLinearSolver() = default;

int PetscLinearSolver::solve(const fem::SparseMatrix& csr, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                             bool reusePreconditioner, const Eigen::VectorXd* guess) {
  auto& m = *impl_;
  const bool reuse = reusePreconditioner && m.size >= 0 &&
                     m.settings.kind != LinearSolverKind::Direct;
  const auto start = std::chrono::steady_clock::now();
  if (m.size < 0) m.create(csr);
  else m.update(csr);
  m.timing.matrix = secondsSince(start);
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
  if (m.size < 0) m.create(blocks);
  else m.update(blocks);
  m.timing.matrix = secondsSince(start);
  return solveAssembled(rhs, x, reuse, guess);
}

int PetscLinearSolver::solveAssembled(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                                      const Eigen::VectorXd* guess) {
  auto& m = *impl_;
  m.timing.preconditioner = m.timing.krylov = 0;
  if (m.settings.kind != LinearSolverKind::LaggedLu) {
    const int iterations = krylovSolve(rhs, x, reuse, guess, m.maxIterations);
    if (iterations < 0) throwFailure();
    return iterations;
  }
  // Lagged LU: a kept factorization gets twice the allowed iterations before the solve is given
  // up and repeated on a new one; needing more than the allowed refactors next time.
  const int allowed = m.settings.laggedIterations;
  const bool keep = !m.refactor;
  int iterations = krylovSolve(rhs, x, keep, guess, keep ? 2 * allowed : m.maxIterations);
  int spent = 0;
  if (iterations < 0 && keep) {
    spent = 2 * allowed;
    iterations = krylovSolve(rhs, x, false, guess, m.maxIterations);
  }
  if (iterations < 0) throwFailure();
  m.refactor = iterations > allowed;
  return spent + iterations;
}

// One KSP solve; the iteration count, or −1 when it diverged or ran out of iterations.
int PetscLinearSolver::krylovSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                                   const Eigen::VectorXd* guess, int maxIterations) {
  auto& m = *impl_;
  auto start = std::chrono::steady_clock::now();
  check(KSPSetReusePreconditioner(m.ksp, reuse ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetReusePreconditioner");
  PetscReal rtol, atol, dtol;
  PetscInt unused;
  check(KSPGetTolerances(m.ksp, &rtol, &atol, &dtol, &unused), "KSPGetTolerances");
  rtol = m.requestedTolerance > 0 ? m.requestedTolerance : m.configuredTolerance;
  check(KSPSetTolerances(m.ksp, rtol, atol, dtol, maxIterations), "KSPSetTolerances");
  check(KSPSetOperators(m.ksp, m.matrix, m.matrix), "KSPSetOperators");
  check(KSPSetUp(m.ksp), "KSPSetUp");
  if (!reuse || m.settings.kind == LinearSolverKind::Direct) ++m.factorizations;
  m.timing.preconditioner += secondsSince(start);
  PetscScalar* values;
  check(VecGetArray(m.b, &values), "VecGetArray");
  for (int i = 0; i < m.size; ++i) values[m.petscIndex(i)] = rhs[i];
  check(VecRestoreArray(m.b, &values), "VecRestoreArray");
  const bool nonzero = guess && guess->size() == m.size && m.settings.kind != LinearSolverKind::Direct;
  if (nonzero) {
    check(VecGetArray(m.x, &values), "VecGetArray");
    for (int i = 0; i < m.size; ++i) values[m.petscIndex(i)] = (*guess)[i];
    check(VecRestoreArray(m.x, &values), "VecRestoreArray");
  } else {
    check(VecSet(m.x, 0.0), "VecSet");
  }
  check(KSPSetInitialGuessNonzero(m.ksp, nonzero ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetInitialGuessNonzero");
  start = std::chrono::steady_clock::now();
  check(KSPSolve(m.ksp, m.b, m.x), "KSPSolve");
  m.timing.krylov += secondsSince(start);
  check(KSPGetConvergedReason(m.ksp, &m.reason), "KSPGetConvergedReason");
  if (m.reason < 0) return -1;
  m.residualRatio = 0.0; // direct: round-off
  if (m.settings.kind != LinearSolverKind::Direct) {
    PetscReal residual, norm;
    check(KSPGetResidualNorm(m.ksp, &residual), "KSPGetResidualNorm");
    check(VecNorm(m.b, NORM_2, &norm), "VecNorm");
    m.residualRatio = norm > 0 ? residual / norm : 0.0;
  }
  PetscInt iterations;
  check(KSPGetIterationNumber(m.ksp, &iterations), "KSPGetIterationNumber");
  const PetscScalar* solution;
  check(VecGetArrayRead(m.x, &solution), "VecGetArrayRead");
  x.resize(m.size);
  for (int i = 0; i < m.size; ++i) x[i] = solution[m.petscIndex(i)];
  check(VecRestoreArrayRead(m.x, &solution), "VecRestoreArrayRead");
  return std::max<int>(1, static_cast<int>(iterations));
}

void PetscLinearSolver::throwFailure() const {
  throw DataError(std::string("fluid linear solve failed: ") + KSPConvergedReasons[impl_->reason] +
                  " (try linear-solver: direct, or a smaller time step)");
}

const PetscLinearSolver::Timing& PetscLinearSolver::lastTiming() const { return impl_->timing; }

int PetscLinearSolver::factorizations() const { return impl_->factorizations; }

double PetscLinearSolver::lastResidualRatio() const { return impl_->residualRatio; }

void PetscLinearSolver::setRelativeTolerance(double tolerance) {
  impl_->requestedTolerance = tolerance;
}

} // namespace systole::fluid::ns
