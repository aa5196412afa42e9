#include "common/fem/PetscSession.hpp"

#include "common/Error.hpp"

#include <petscsys.h>

#include <memory>
#include <mutex>

namespace systole::fem {
namespace {

struct PetscLifetime {
  PetscLifetime() {
    // No PETSc signal handlers: a crash must reach the sanitizer or the default handler.
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    if (PetscInitializeNoArguments() != 0) throw Error("PETSc failed to initialize");
  }
  ~PetscLifetime() { PetscFinalize(); }
};

} // namespace

void ensurePetsc() {
  static std::once_flag once;
  static std::unique_ptr<PetscLifetime> lifetime;
  std::call_once(once, [] { lifetime = std::make_unique<PetscLifetime>(); });
}

int worldRank() {
  ensurePetsc();
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  return rank;
}

int worldSize() {
  ensurePetsc();
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  return size;
}

} // namespace systole::fem
