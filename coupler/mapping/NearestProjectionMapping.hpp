#pragma once
// Nearest-projection mapping (seed section 2.4, eq. 2-3): each `to` vertex is projected onto the
// nearest face of the `from` mesh and takes the blend of that face's vertex values at the
// projection (linear on triangles and on the edges of a 2D interface, bilinear on quads); where
// the projection falls outside every face, the nearest edge (linear along it) or the nearest
// vertex is used instead. Exact for constant and, on edges, triangles and parallelogram quads,
// linear fields; second order otherwise. Needs faces (edges count) on the `from` mesh: the source
// for consistent mappings, the target for conservative ones. Cost: compute
// O((n_from + n_to) log n_from), map O(n_to) (<= 4 weights per vertex).
#include "coupler/mesh/LargeArray.hpp"
#include "coupler/mapping/Mapping.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace systole::mapping {

class NearestProjectionMapping final : public Mapping {
public:
  using Mapping::Mapping;
  std::string name() const override;

protected:
  void computeImpl(const mesh::Mesh& from, const mesh::Mesh& to) override;
  void mapConsistent(std::span<const double> in, std::span<double> out,
                     int dimension) const override;
  void mapConservative(std::span<const double> in, std::span<double> out,
                       int dimension) const override;

private:
  /// Row t of W: up to 4 `from` vertex ids with weights (unused slots: weight 0, id of slot 0).
  struct Row {
    std::array<std::uint32_t, 4> vertices;
    std::array<double, 4> weights;
  };
  mesh::LargeArray<Row> rows_;
};

} // namespace systole::mapping
