#include "fluid-solver/ns/PetscLinearSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"

#include <petscksp.h>

#include <algorithm>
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
    check(MatCreateVecs(matrix, &x, &b), "MatCreateVecs");
    check(KSPCreate(PETSC_COMM_SELF, &ksp), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp, prefix.c_str()), "KSPSetOptionsPrefix");
    std::string options;
    const std::string p = "-" + prefix;
    if (settings.kind == LinearSolverKind::Direct) {
      options = p + "ksp_type preonly " + p + "pc_type lu " + p +
                "pc_factor_mat_solver_type mumps ";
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
                             bool reusePreconditioner) {
  auto& m = *impl_;
  const bool reuse = reusePreconditioner && m.size >= 0 &&
                     m.settings.kind == LinearSolverKind::FieldSplit;
  if (m.size < 0) m.create(csr);
  else m.update(csr);
  check(KSPSetReusePreconditioner(m.ksp, reuse ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetReusePreconditioner");
  check(KSPSetOperators(m.ksp, m.matrix, m.matrix), "KSPSetOperators");
  PetscScalar* values;
  check(VecGetArray(m.b, &values), "VecGetArray");
  for (int i = 0; i < m.size; ++i) values[i] = rhs[i];
  check(VecRestoreArray(m.b, &values), "VecRestoreArray");
  check(VecSet(m.x, 0.0), "VecSet");
  check(KSPSolve(m.ksp, m.b, m.x), "KSPSolve");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(m.ksp, &reason), "KSPGetConvergedReason");
  if (reason < 0)
    throw DataError(std::string("fluid linear solve failed: ") + KSPConvergedReasons[reason] +
                    " (try linear-solver: direct, or a smaller time step)");
  PetscInt iterations;
  check(KSPGetIterationNumber(m.ksp, &iterations), "KSPGetIterationNumber");
  const PetscScalar* solution;
  check(VecGetArrayRead(m.x, &solution), "VecGetArrayRead");
  x.resize(m.size);
  for (int i = 0; i < m.size; ++i) x[i] = solution[i];
  check(VecRestoreArrayRead(m.x, &solution), "VecRestoreArrayRead");
  return std::max<int>(1, static_cast<int>(iterations));
}

} // namespace systole::fluid::ns
