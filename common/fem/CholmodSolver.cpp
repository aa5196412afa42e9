#include "common/fem/CholmodSolver.hpp"

#include "common/Error.hpp"

#include <cholmod.h>

#include <cstring>

namespace systole::fem {

struct CholmodSolver::State {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  const SparsityPattern* analysed = nullptr; // pattern the symbolic analysis belongs to
  std::shared_ptr<const SparsityPattern> keepAlive;
  std::vector<double> values;
  cholmod_sparse view{};
  int rows = 0;
};

CholmodSolver::CholmodSolver() : state_(std::make_unique<State>()) {
  cholmod_start(&state_->common);
  state_->common.print = 0;
  // Supernodal where it pays (CHOLMOD_AUTO: flops per nonzero of L >= 40, e.g. 3D meshes),
  // simplicial on small 2D ones (the 3266-dof Turek-Hron flag: 2.4 ms a factorization instead of
  // 7.6, 0.13 ms a solve instead of 0.22). Always LL' (final_ll: simplicial LDL' would silently
  // accept indefinite matrices).
  state_->common.supernodal = CHOLMOD_AUTO;
  state_->common.final_ll = 1;
}

CholmodSolver::~CholmodSolver() {
  if (state_->factor) cholmod_free_factor(&state_->factor, &state_->common);
  cholmod_finish(&state_->common);
}

void CholmodSolver::setOperator(const SparseMatrix& A) {
  State& s = *state_;
  s.values = A.values();
  s.rows = A.rows();
  // The full symmetric CSR read as CSC is the same matrix; stype=1 uses its upper triangle.
  cholmod_sparse& v = s.view;
  v.nrow = v.ncol = A.rows();
  v.nzmax = A.pattern().nonZeros();
  v.p = const_cast<int*>(A.pattern().rowStart.data());
  v.i = const_cast<int*>(A.pattern().columns.data());
  v.nz = nullptr;
  v.x = s.values.data();
  v.z = nullptr;
  v.stype = 1;
  v.itype = CHOLMOD_INT;
  v.xtype = CHOLMOD_REAL;
  v.dtype = CHOLMOD_DOUBLE;
  v.sorted = 1;
  v.packed = 1;
  if (s.analysed != &A.pattern() || !s.factor) {
    if (s.factor) cholmod_free_factor(&s.factor, &s.common);
    s.factor = cholmod_analyze(&v, &s.common);
    if (!s.factor) throw DataError("cholmod: symbolic analysis failed (out of memory?)");
    s.analysed = &A.pattern();
    s.keepAlive = A.sharedPattern();
  }
  cholmod_factorize(&v, s.factor, &s.common);
  if (s.common.status == CHOLMOD_NOT_POSDEF)
    throw DataError("cholmod: the matrix is not positive definite (column " +
                    std::to_string(s.factor->minor) +
                    "); a structure near buckling or unconstrained needs linear-solver: petsc "
                    "with '-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps'");
  if (s.common.status < CHOLMOD_OK) throw DataError("cholmod: factorization failed");
}

void CholmodSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  State& s = *state_;
  cholmod_dense* rhs = cholmod_allocate_dense(s.rows, 1, s.rows, CHOLMOD_REAL, &s.common);
  std::memcpy(rhs->x, b.data(), sizeof(double) * s.rows);
  cholmod_dense* solution = cholmod_solve(CHOLMOD_A, s.factor, rhs, &s.common);
  if (!solution) {
    cholmod_free_dense(&rhs, &s.common);
    throw DataError("cholmod: solve failed");
  }
  x.resize(s.rows);
  std::memcpy(x.data(), solution->x, sizeof(double) * s.rows);
  cholmod_free_dense(&solution, &s.common);
  cholmod_free_dense(&rhs, &s.common);
}

} // namespace systole::fem
