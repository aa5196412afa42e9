#pragma once
// Reading meshes through the gmsh C++ API: from a .msh file (format 4 or 2) or from the model
// currently held by gmsh (tests build geometry and mesh it in-process), in the process's one gmsh
// session (common/fem/GmshSession.hpp).
#include "common/fem/GmshSession.hpp"
#include "common/fem/Mesh.hpp"

#include <string>

namespace systole::fem {

/// Reads a mesh file (a .geo file is meshed with its own settings). Throws ConfigError naming the
/// path when it cannot be read, DataError for element types this code does not support. Does not
/// validate(); call it on the result. Replaces gmsh's current model.
Mesh readGmshMesh(const std::string& path);

/// Reads a .geo (or .msh) file and meshes it with gmsh: elements of `order` (1 or 2), largest
/// element size `sizeMax` (0 keeps the file's own setting), quadrilaterals/hexahedra by
/// recombination when `recombine`. Throws ConfigError naming the file when gmsh fails.
Mesh generateGmshMesh(const std::string& path, int order, double sizeMax, bool recombine = false);

/// Builds a Mesh from gmsh's current model (after gmsh::model::mesh::generate). `source` names it
/// in error messages.
Mesh meshFromGmshModel(const std::string& source);

} // namespace systole::fem
