#include "common/fem/LinearSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/CholmodSolver.hpp"
#include "common/fem/DistributedPetscSolver.hpp"
#include "common/fem/PetscSession.hpp"
#include "common/fem/PetscSolver.hpp"
#include "common/fem/UmfpackSolver.hpp"

namespace systole::fem {

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverOptions& options) {
  if (options.kind == "cholmod") return std::make_unique<CholmodSolver>();
  if (options.kind == "umfpack") return std::make_unique<UmfpackSolver>();
  if (options.kind == "petsc")
    return std::make_unique<PetscSolver>(options.petscOptions, options.relativeTolerance);
  if (options.kind == "petsc-mpi")
    return std::make_unique<DistributedPetscSolver>(options.petscOptions, options.relativeTolerance);
  throw ConfigError("linear solver '" + options.kind + "' is unknown; use cholmod, umfpack, petsc or petsc-mpi");
}

} // namespace systole::fem
