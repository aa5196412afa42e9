#pragma once
// Nearest-face queries on one mesh's triangles, quads and edges (the segments of a 2D interface
// are its faces), backed by a Boost.Geometry R-tree of face bounding boxes (pimpl, like
// VertexIndex). The answer is exact: the face whose nearest point is nearest to the query, with
// seed eq. 2/3 weights there, linear ones on a segment (see FaceProjection.hpp).
//
// Face numbering, in every answer and argument: triangles are faces 0 .. T-1, quads T .. T+Q-1,
// edges T+Q .. T+Q+E-1, each list in mesh order.
//
// Ownership: the index borrows the mesh (positions and faces are read at every query): the mesh
// must outlive the index and not change while it is used. Mappings build one in compute() only.
#include "coupler/mesh/FaceProjection.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace systole::mesh {

struct Mesh;

class FaceIndex {
public:
  /// The nearest point of the mesh surface to a query, as vertex ids and weights.
  struct Closest {
    ProjectionKind kind = ProjectionKind::Vertex;
    int count = 0;                      ///< vertices used (first `count` entries below)
    std::array<std::int32_t, 4> vertices{}; ///< mesh vertex ids
    std::array<double, 4> weights{};        ///< sum to 1
    std::size_t face = 0; ///< face id (numbering above)
    double lambda = 0, mu = 0; ///< Face only: parametric position on that face
    double distance = 0;       ///< [m]
  };

  /// Builds the index in one bulk (packing) pass, O(F log F) for F faces.
  /// Preconditions: mesh.validate() passed. Throws systole::DataError naming the mesh if it has
  /// no face (no triangle, quad or edge).
  explicit FaceIndex(const Mesh& mesh);
  ~FaceIndex();
  FaceIndex(FaceIndex&&) noexcept;
  FaceIndex& operator=(FaceIndex&&) noexcept;

  std::size_t faceCount() const;

  /// The vertex ids of face `face` (2, 3 or 4, in face order). Precondition: face < faceCount().
  /// The span is valid as long as the mesh's face lists are not changed.
  std::span<const std::int32_t> corners(std::size_t face) const;

  /// No hint for closest().
  static constexpr std::size_t kNoHint = static_cast<std::size_t>(-1);

  /// The nearest point of any face to xyz; ties go to the lowest face id, so the answer does not
  /// depend on the tree's layout. `hint`: a face probably near xyz (say, the answer for the
  /// previous point of a mesh walked in order); from a near hint the search walks across
  /// neighbouring faces instead of a nearest-box query. It never changes the answer.
  /// Thread-safe (const, no shared scratch).
  /// Cost: one or two tree queries plus a projection onto each face whose box comes near.
  Closest closest(const double* xyz, std::size_t hint = kNoHint) const;

private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

} // namespace systole::mesh
