#pragma once
// LinearSolver over all ranks of PETSC_COMM_WORLD. Each rank passes its PARTIAL matrix (the sum
// of its own cells' contributions, same pattern on every rank) and the FULL right-hand side
// (identical on every rank); the matrix is summed into a MatMPIAIJ whose rows are split in
// contiguous ranges (petsc::DistributedMatrix), solved by the KSP of the option string, and the
// full solution is returned on every rank. Rows constrained to the identity on every rank sum to
// (ranks × identity): with a zero right-hand side there, the solution is unchanged.
#include "common/fem/PetscSolver.hpp"

namespace systole::fem {

class DistributedPetscSolver : public PetscSolver {
public:
  DistributedPetscSolver(const std::string& options, double relativeTolerance);
};

} // namespace systole::fem
