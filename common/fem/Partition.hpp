#pragma once
// Splitting a mesh's cells among N MPI ranks by recursive coordinate bisection of the cell
// centroids (each cut along the longest extent, at the weighted median), which gives compact,
// balanced parts without a graph library. Every rank holds the whole mesh (replicated, read by
// each rank) and owns the cells of its part: it assembles only those, and the global system is
// summed by PETSc (DistributedPetscSolver). Nodes shared by parts are "ghosts" only in the sense
// that several ranks add to their rows; PETSc's assembly sends those contributions to the row's
// owner.
#include "common/fem/Mesh.hpp"

#include <vector>

namespace systole::fem {

/// The rank (0..parts-1) owning each cell, per block of mesh.cells (same layout).
std::vector<std::vector<int>> partitionCells(const Mesh& mesh, int parts);

} // namespace systole::fem
