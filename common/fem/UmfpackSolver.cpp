#include "common/fem/UmfpackSolver.hpp"

#include "common/Error.hpp"

#include <umfpack.h>

#include <vector>

namespace systole::fem {

// The 64-bit interface (umfpack_dl_*): the 32-bit one runs out of integer workspace on 3D
// problems of about 10^5 dofs ("status -1", out of memory, on the 103,944-dof bench tube).
struct UmfpackSolver::State {
  void* symbolic = nullptr;
  void* numeric = nullptr;
  const SparsityPattern* analysed = nullptr; // pattern the symbolic analysis belongs to
  std::shared_ptr<const SparsityPattern> keepAlive;
  std::vector<SuiteSparse_long> starts, indices; // that pattern in 64-bit indices
  std::vector<double> values;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  SuiteSparse_long rows = 0;
};

UmfpackSolver::UmfpackSolver() : state_(std::make_unique<State>()) {
  umfpack_dl_defaults(state_->control);
}

UmfpackSolver::~UmfpackSolver() {
  if (state_->numeric) umfpack_dl_free_numeric(&state_->numeric);
  if (state_->symbolic) umfpack_dl_free_symbolic(&state_->symbolic);
}

void UmfpackSolver::setOperator(const SparseMatrix& A) {
  State& s = *state_;
  s.values = A.values();
  s.rows = A.rows();
  // Our compressed rows read as compressed columns are Aᵀ: solve() asks UMFPACK for Aᵀ's
  // transpose, so the pattern is only widened to 64 bits, not transposed.
  if (s.analysed != &A.pattern() || !s.symbolic) {
    if (s.symbolic) umfpack_dl_free_symbolic(&s.symbolic);
    s.starts.assign(A.pattern().rowStart.begin(), A.pattern().rowStart.end());
    s.indices.assign(A.pattern().columns.begin(), A.pattern().columns.end());
    const long status = umfpack_dl_symbolic(s.rows, s.rows, s.starts.data(), s.indices.data(), s.values.data(),
                                            &s.symbolic, s.control, s.info);
    if (status != UMFPACK_OK)
      throw DataError("umfpack: symbolic analysis failed (status " + std::to_string(status) +
                      "; -1 is out of memory)");
    s.analysed = &A.pattern();
    s.keepAlive = A.sharedPattern();
  }
  if (s.numeric) umfpack_dl_free_numeric(&s.numeric);
  const long status =
      umfpack_dl_numeric(s.starts.data(), s.indices.data(), s.values.data(), s.symbolic, &s.numeric, s.control, s.info);
  if (status == UMFPACK_WARNING_singular_matrix)
    throw DataError("umfpack: the matrix is singular; check that every rigid-body motion is "
                    "constrained (boundary: fixed or symmetry groups)");
  if (status != UMFPACK_OK)
    throw DataError("umfpack: factorization failed (status " + std::to_string(status) +
                    (status == UMFPACK_ERROR_out_of_memory ? ", out of memory" : "") + ")");
}

void UmfpackSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  State& s = *state_;
  x.resize(s.rows);
  const long status = umfpack_dl_solve(UMFPACK_At, s.starts.data(), s.indices.data(), s.values.data(), x.data(),
                                       b.data(), s.numeric, s.control, s.info);
  if (status != UMFPACK_OK) throw DataError("umfpack: solve failed (status " + std::to_string(status) + ")");
}

} // namespace systole::fem
