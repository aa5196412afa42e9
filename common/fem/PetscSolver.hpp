#pragma once
// LinearSolver backed by a PETSc KSP (petsc::Ksp) configured by an option string. This class: on
// PETSC_COMM_SELF, the matrix is this rank's whole system; DistributedPetscSolver: the same over
// all ranks, each passing its part.
#include "common/fem/LinearSolver.hpp"

#include <memory>

namespace systole::fem {

namespace petsc {
class CsrMatrix;
class Ksp;
} // namespace petsc

class PetscSolver : public LinearSolver {
public:
  PetscSolver(const std::string& options, double relativeTolerance);
  ~PetscSolver() override;
  void setOperator(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  int lastIterations() const override;
  std::string describe() const override { return description_ + options_; }

protected:
  /// The KSP on `matrix`'s communicator; `description` starts describe().
  PetscSolver(std::unique_ptr<petsc::CsrMatrix> matrix, const std::string& description,
              const std::string& options, double relativeTolerance);

private:
  std::unique_ptr<petsc::CsrMatrix> matrix_;
  std::unique_ptr<petsc::Ksp> ksp_;
  std::string description_, options_;
};

} // namespace systole::fem
