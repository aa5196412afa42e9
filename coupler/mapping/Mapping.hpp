#pragma once
// Base of every mapping between two meshes (template method): the public non-virtual compute() and
// map() do every check once and apply the constraint, so an algorithm only implements one linear
// interpolation operator W and its transpose on inputs known to be valid.
//
// Constraints (config::MappingConstraint):
// - consistent: target = W source, W interpolating from the source to the target mesh. For
//   intensive data (pressure, displacement, temperature): constants are kept.
// - conservative: target = W^T source, W interpolating from the *target* to the source mesh. For
//   totals (nodal forces): the sum over the mesh is kept. Since W reproduces constants only to
//   rounding (and an RBF without polynomial only approximately), map() adds the remaining defect
//   (sum of source - sum of target, per component) back with fixed weights a = W^T 1 / sum(W^T 1),
//   the target image of a uniform source field: a linear map, and totals agree to rounding.
// - scaled-consistent: consistent, then each component is scaled so that its surface integral
//   (lumped vertex areas) on the target equals that on the source. Needs faces on both meshes
//   (edges count: in 2D the integral is per unit depth, see mesh/VertexAreas.hpp).
//
// Lifecycle: compute(source, target) once the meshes are known (again after a mesh changes), then
// map() any number of times, from any number of threads. A mapping keeps no reference to the
// meshes.
#include "coupler/config/Scene.hpp"
#include "coupler/mesh/Mesh.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace systole::mapping {

class Mapping {
public:
  explicit Mapping(config::MappingConstraint constraint = config::MappingConstraint::Consistent);
  virtual ~Mapping();

  /// Validates both meshes (mesh::Mesh::validate(), throws systole::DataError), remembers their
  /// names and vertex counts, then computes the mapping from source to target. Throws DataError
  /// (naming the mesh) if the method or constraint needs faces that a mesh lacks.
  /// Postcondition: map() may be called. If this throws, the mapping is left uncomputed.
  void compute(const mesh::Mesh& source, const mesh::Mesh& target);

  /// Maps values on the source vertices to the target vertices.
  /// Layout: `dimension` values per vertex, interleaved (scalar: v0 v1 ...; vector: x0 y0 z0 x1
  /// ...), vertices in mesh order. Preconditions, each checked: compute() was called (else
  /// systole::Error); dimension is 1 or 3, source.size() == dimension * source vertex count and
  /// target.size() == dimension * target vertex count (else systole::DataError naming both meshes
  /// and the expected size). The two spans must not overlap. Postcondition: every target value is
  /// overwritten; for a conservative mapping, each component's sum over the target equals its sum
  /// over the source to rounding.
  void map(std::span<const double> source, std::span<double> target, int dimension) const;

  /// Short method name for messages, e.g. "nearest-neighbor".
  virtual std::string name() const = 0;
  config::MappingConstraint constraint() const { return constraint_; }

protected:
  /// Computes W, interpolating values on mesh `from` to the vertices of mesh `to`: compute()
  /// passes (source, target) for consistent constraints, (target, source) for conservative.
  /// Both meshes are valid. Throws DataError for a mesh the method cannot work on.
  virtual void computeImpl(const mesh::Mesh& from, const mesh::Mesh& to) = 0;
  /// out = W in: `in` on from's vertices, `out` on to's (sizes checked; overwrite every value).
  virtual void mapConsistent(std::span<const double> in, std::span<double> out,
                             int dimension) const = 0;
  /// out = W^T in: `in` on to's vertices, `out` on from's (sizes checked; overwrite every value).
  virtual void mapConservative(std::span<const double> in, std::span<double> out,
                               int dimension) const = 0;

private:
  config::MappingConstraint constraint_;
  bool computed_ = false;
  std::string sourceName_, targetName_;
  std::size_t sourceVertices_ = 0, targetVertices_ = 0;
  std::vector<double> defectWeights_;             ///< conservative: a, one per target vertex
  std::vector<double> sourceAreas_, targetAreas_; ///< scaled-consistent: lumped vertex areas
};

} // namespace systole::mapping
