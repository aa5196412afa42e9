#include "common/fem/UmfpackSolver.hpp"

#include "common/Error.hpp"

#include <umfpack.h>

namespace systole::fem {

struct UmfpackSolver::State {
  void* symbolic = nullptr;
  void* numeric = nullptr;
  const SparsityPattern* analysed = nullptr; // pattern the symbolic analysis belongs to
  std::shared_ptr<const SparsityPattern> keepAlive;
  std::vector<double> values;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  int rows = 0;
};

UmfpackSolver::UmfpackSolver() : state_(std::make_unique<State>()) {
  umfpack_di_defaults(state_->control);
}

UmfpackSolver::~UmfpackSolver() {
  if (state_->numeric) umfpack_di_free_numeric(&state_->numeric);
  if (state_->symbolic) umfpack_di_free_symbolic(&state_->symbolic);
}

void UmfpackSolver::setOperator(const SparseMatrix& A) {
  State& s = *state_;
  s.values = A.values();
  s.rows = A.rows();
  // Our compressed rows read as compressed columns are Aᵀ: solve() asks UMFPACK for Aᵀ's
  // transpose, so no copy of the pattern is needed.
  const int* p = A.pattern().rowStart.data();
  const int* i = A.pattern().columns.data();
  if (s.analysed != &A.pattern() || !s.symbolic) {
    if (s.symbolic) umfpack_di_free_symbolic(&s.symbolic);
    if (umfpack_di_symbolic(s.rows, s.rows, p, i, s.values.data(), &s.symbolic, s.control, s.info) !=
        UMFPACK_OK)
      throw DataError("umfpack: symbolic analysis failed (out of memory?)");
    s.analysed = &A.pattern();
    s.keepAlive = A.sharedPattern();
  }
  if (s.numeric) umfpack_di_free_numeric(&s.numeric);
  const int status = umfpack_di_numeric(p, i, s.values.data(), s.symbolic, &s.numeric, s.control, s.info);
  if (status == UMFPACK_WARNING_singular_matrix)
    throw DataError("umfpack: the matrix is singular; check that every rigid-body motion is "
                    "constrained (boundary: fixed or symmetry groups)");
  if (status != UMFPACK_OK) throw DataError("umfpack: factorization failed (status " + std::to_string(status) + ")");
}

void UmfpackSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  State& s = *state_;
  x.resize(s.rows);
  const int status = umfpack_di_solve(UMFPACK_At, s.analysed->rowStart.data(), s.analysed->columns.data(),
                                      s.values.data(), x.data(), b.data(), s.numeric, s.control, s.info);
  if (status != UMFPACK_OK) throw DataError("umfpack: solve failed (status " + std::to_string(status) + ")");
}

} // namespace systole::fem
