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
  // Node-blocked storage (blockNodes > 0, ilu): unknown f·blockNodes + a is PETSc's a·fields + f.
  int blockNodes = 0, fields = 0;
  std::vector<int> blockSlot; // CSR entry → its place in PETSc's BAIJ values (blocks column-major)

  bool blocked() const { return blockNodes > 0; }
  int petscIndex(int unknown) const {
    return blocked() ? (unknown % blockNodes) * fields + unknown / blockNodes : unknown;
  }

  void createBlocked(const fem::SparseMatrix& csr) {
    const auto& pattern = csr.pattern();
    fields = size / blockNodes;
    std::vector<PetscInt> blockRowStart(1, 0), blockColumns;
    // Every field couples the same nodes: the first field's rows give the block pattern.
    for (int a = 0; a < blockNodes; ++a) {
      std::vector<PetscInt> nodes;
      for (int k = pattern.rowStart[a]; k < pattern.rowStart[a + 1]; ++k)
        nodes.push_back(pattern.columns[k] % blockNodes);
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      blockColumns.insert(blockColumns.end(), nodes.begin(), nodes.end());
      blockRowStart.push_back(static_cast<PetscInt>(blockColumns.size()));
    }
    const int area = fields * fields;
    blockSlot.resize(pattern.columns.size());
    for (int row = 0; row < size; ++row) {
      const int field = row / blockNodes, a = row % blockNodes;
      const auto begin = blockColumns.begin() + blockRowStart[a];
      const auto end = blockColumns.begin() + blockRowStart[a + 1];
      for (int k = pattern.rowStart[row]; k < pattern.rowStart[row + 1]; ++k) {
        const int column = pattern.columns[k];
        const auto found = std::lower_bound(begin, end, column % blockNodes);
        if (found == end || *found != column % blockNodes)
          throw DataError("fluid linear solver: the block pattern misses an entry (internal error)");
        const int block = static_cast<int>(found - blockColumns.begin());
        blockSlot[k] = block * area + (column / blockNodes) * fields + field;
      }
    }
    check(MatCreate(PETSC_COMM_SELF, &matrix), "MatCreate");
    check(MatSetSizes(matrix, size, size, size, size), "MatSetSizes");
    check(MatSetType(matrix, MATSEQBAIJ), "MatSetType");
    check(MatSeqBAIJSetPreallocationCSR(matrix, fields, blockRowStart.data(), blockColumns.data(),
                                        nullptr),
          "MatSeqBAIJSetPreallocationCSR");
  }

  void create(const fem::SparseMatrix& csr) {
    size = csr.rows();
    const auto& pattern = csr.pattern();
    if (settings.kind != LinearSolverKind::Ilu || size % std::max(blockNodes, 1) != 0)
      blockNodes = 0;
    if (blocked()) {
      createBlocked(csr);
      update(csr);
    } else {
      std::vector<PetscInt> rows(pattern.rowStart.begin(), pattern.rowStart.end());
      std::vector<PetscInt> columns(pattern.columns.begin(), pattern.columns.end());
      check(MatCreate(PETSC_COMM_SELF, &matrix), "MatCreate");
      check(MatSetSizes(matrix, size, size, size, size), "MatSetSizes");
      check(MatSetType(matrix, MATSEQAIJ), "MatSetType");
      check(MatSeqAIJSetPreallocationCSR(matrix, rows.data(), columns.data(), csr.values().data()),
            "MatSeqAIJSetPreallocationCSR");
    }
    check(MatCreateVecs(matrix, &x, &b), "MatCreateVecs");
    check(KSPCreate(PETSC_COMM_SELF, &ksp), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp, prefix.c_str()), "KSPSetOptionsPrefix");
    std::string options;
    const std::string p = "-" + prefix;
    if (settings.kind == LinearSolverKind::Direct) {
      options = p + "ksp_type preonly " + p + "pc_type lu " + p +
                "pc_factor_mat_solver_type mumps ";
    } else if (settings.kind == LinearSolverKind::Ilu) {
      // Reverse Cuthill–McKee before the factorization: measured 17 instead of 23 iterations
      // per step on the bench pipe (bench/fluid).
      options = p + "ksp_type gmres " + p + "ksp_gmres_restart 100 " + p + "pc_type ilu " + p +
                "pc_factor_mat_ordering_type rcm ";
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
    if (blocked()) {
      if (csr.values().size() != blockSlot.size())
        throw DataError("fluid linear solver: the matrix pattern changed (internal error)");
      const double* values = csr.values().data();
      PetscScalar* blocks;
      check(MatSeqBAIJGetArray(matrix, &blocks), "MatSeqBAIJGetArray");
      for (std::size_t k = 0; k < blockSlot.size(); ++k) blocks[blockSlot[k]] = values[k];
      check(MatSeqBAIJRestoreArray(matrix, &blocks), "MatSeqBAIJRestoreArray");
      // Assembling marks the values as changed (or a new factorization would be skipped).
      check(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
      check(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
      return;
    }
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

PetscLinearSolver::PetscLinearSolver(const LinearSolverSettings& settings, int velocityUnknowns,
                                     int blockNodes)
    : impl_(std::make_unique<Impl>()) {
  impl_->blockNodes = blockNodes;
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
                     m.settings.kind != LinearSolverKind::Direct;
  if (m.size < 0) m.create(csr);
  else m.update(csr);
  check(KSPSetReusePreconditioner(m.ksp, reuse ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetReusePreconditioner");
  check(KSPSetOperators(m.ksp, m.matrix, m.matrix), "KSPSetOperators");
  PetscScalar* values;
  check(VecGetArray(m.b, &values), "VecGetArray");
  for (int i = 0; i < m.size; ++i) values[m.petscIndex(i)] = rhs[i];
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
  for (int i = 0; i < m.size; ++i) x[i] = solution[m.petscIndex(i)];
  check(VecRestoreArrayRead(m.x, &solution), "VecRestoreArrayRead");
  return std::max<int>(1, static_cast<int>(iterations));
}

} // namespace systole::fluid::ns
