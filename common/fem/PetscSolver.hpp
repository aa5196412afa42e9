#pragma once
// LinearSolver backed by a PETSc KSP on PETSC_COMM_SELF (the matrix is this rank's whole system).
#include "common/fem/LinearSolver.hpp"

#include <memory>

namespace systole::fem {

class PetscSolver : public LinearSolver {
public:
  PetscSolver(const std::string& options, double relativeTolerance);
  ~PetscSolver() override;
  void setOperator(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  int lastIterations() const override;
  std::string describe() const override { return "petsc " + options_; }

private:
  struct State;
  std::unique_ptr<State> state_;
  std::string options_;
};

} // namespace systole::fem
