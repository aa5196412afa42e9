#include "common/fem/PetscSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/DistributedPetscSolver.hpp"
#include "common/fem/PetscKsp.hpp"
#include "common/fem/PetscMatrix.hpp"

namespace systole::fem {

PetscSolver::PetscSolver(const std::string& options, double relativeTolerance)
    : PetscSolver(std::make_unique<petsc::SequentialMatrix>(), "petsc ", options, relativeTolerance) {}

PetscSolver::PetscSolver(std::unique_ptr<petsc::CsrMatrix> matrix, const std::string& description,
                         const std::string& options, double relativeTolerance)
    : matrix_(std::move(matrix)),
      ksp_(std::make_unique<petsc::Ksp>(matrix_->communicator(), "fem", "", options, relativeTolerance)),
      description_(description), options_(options) {}

DistributedPetscSolver::DistributedPetscSolver(const std::string& options, double relativeTolerance)
    : PetscSolver(std::make_unique<petsc::DistributedMatrix>(), "petsc (MPI) ", options,
                  relativeTolerance) {}

PetscSolver::~PetscSolver() = default;

void PetscSolver::setOperator(const SparseMatrix& A) { ksp_->setOperator(matrix_->assign(A)); }

void PetscSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  matrix_->load(b);
  if (!ksp_->solve(matrix_->rhs(), matrix_->solution()))
    throw DataError("petsc: the linear solve diverged (" + std::string(ksp_->reason()) +
                    ") with options '" + options_ + "'; try a direct solver or another preconditioner");
  matrix_->store(x);
}

int PetscSolver::lastIterations() const { return ksp_->iterations(); }

} // namespace systole::fem
