#include "coupler/mapping/PressureToForce.hpp"

#include "common/Error.hpp"
#include "coupler/mesh/VertexAreas.hpp"

namespace systole::mapping {

PressureToForce::PressureToForce(const mesh::Mesh& mesh) : meshName_(mesh.name) {
  mesh.validate();
  if (!mesh.hasFaces())
    throw DataError("mesh " + mesh.name +
                    (mesh.owner.empty() ? "" : " of participant " + mesh.owner) +
                    " has no faces, but convert: pressure-to-force needs face areas; send its "
                    "edges (2D), triangles or quads");
  areaVectors_ = mesh::vertexAreaVectors(mesh);
}

void PressureToForce::apply(std::span<const double> pressure, std::span<double> force) const {
  const std::size_t n = vertexCount();
  if (pressure.size() != n || force.size() != 3 * n)
    throw DataError("pressure-to-force on mesh " + meshName_ + ": got " +
                    std::to_string(pressure.size()) + " pressures and room for " +
                    std::to_string(force.size()) + " force values, expected " + std::to_string(n) +
                    " and " + std::to_string(3 * n) + " (3 x " + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < 3; ++d) force[3 * i + d] = pressure[i] * areaVectors_[3 * i + d];
}

} // namespace systole::mapping
