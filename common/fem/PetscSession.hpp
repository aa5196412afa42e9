#pragma once
// PETSc (and through it MPI) initialized once per process. PetscInitialize calls MPI_Init when
// MPI is not yet initialized, which works for a process started without mpirun (an MPI
// singleton); PetscFinalize runs at process exit. If MPI was initialized by someone else before,
// PETSc leaves MPI_Finalize to them.
namespace systole::fem {

/// Idempotent; thread-safe. Throws Error if PETSc cannot start.
void ensurePetsc();

/// Rank and size of MPI_COMM_WORLD (calls ensurePetsc()).
int worldRank();
int worldSize();

} // namespace systole::fem
