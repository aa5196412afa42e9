#pragma once
// LinearSolver over all ranks of PETSC_COMM_WORLD. Each rank passes its PARTIAL matrix (the sum
// of its own cells' contributions, same pattern on every rank) and the FULL right-hand side
// (identical on every rank); the matrix is summed into a MatMPIAIJ whose rows are split in
// contiguous ranges, solved by the KSP of the option string, and the full solution is returned
// on every rank. Rows constrained to the identity on every rank sum to (ranks × identity): with a
// zero right-hand side there, the solution is unchanged.
#include "common/fem/LinearSolver.hpp"

#include <memory>

namespace systole::fem {

class DistributedPetscSolver : public LinearSolver {
public:
  DistributedPetscSolver(const std::string& options, double relativeTolerance);
  ~DistributedPetscSolver() override;
  void setOperator(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  int lastIterations() const override;
  std::string describe() const override { return "petsc (MPI) " + options_; }

private:
  struct State;
  std::unique_ptr<State> state_;
  std::string options_;
};

} // namespace systole::fem
