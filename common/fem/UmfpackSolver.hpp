#pragma once
// LinearSolver backed by SuiteSparse UMFPACK (one rank, general square matrices: LU with partial
// pivoting), through its 64-bit interface (umfpack_dl: 10^5 dofs in 3D exhaust the 32-bit one's
// integer workspace). For tangents that are not symmetric, e.g. with the load stiffness of
// follower pressure whose magnitude varies over the surface.
#include "common/fem/LinearSolver.hpp"

#include <memory>

namespace systole::fem {

class UmfpackSolver : public LinearSolver {
public:
  UmfpackSolver();
  ~UmfpackSolver() override;
  void setOperator(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  std::string describe() const override { return "umfpack"; }

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace systole::fem
