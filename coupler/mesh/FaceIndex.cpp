#include "coupler/mesh/FaceIndex.hpp"

#include "common/Error.hpp"
#include "coupler/mesh/Mesh.hpp"
#include "coupler/mesh/TreeArena.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace systole::mesh {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {
using Point = bg::model::point<double, 3, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Entry = std::pair<Box, std::uint32_t>; // bounding box, face id
} // namespace

struct FaceIndex::Tree {
  explicit Tree(const Mesh& m) : mesh(m) {}
  const Mesh& mesh;
  const std::vector<std::int32_t>& triangles = mesh.triangles;
  const std::vector<std::int32_t>& quads = mesh.quads;
  const std::vector<std::int32_t>& edges = mesh.edges;
  // Nodes from an arena (TreeArena.hpp), freed with the tree.
  using RTree = bgi::rtree<Entry, bgi::rstar<16>, bgi::indexable<Entry>, bgi::equal_to<Entry>,
                           TreeAllocator<Entry>>;
  RTree rtree{bgi::rstar<16>(), bgi::indexable<Entry>(), bgi::equal_to<Entry>(),
              TreeAllocator<Entry>(std::make_shared<TreeArena>())};

  // Faces around each vertex (CSR): faces of vertex v are aroundFace[aroundStart[v] ..
  // aroundStart[v + 1]). For the walk from a hint towards the nearest face.
  LargeArray<std::uint32_t> aroundStart, aroundFace;

  std::size_t faceCount() const {
    return triangles.size() / 3 + quads.size() / 4 + edges.size() / 2;
  }
  // Numbering of FaceIndex.hpp: triangles, quads, edges.
  const std::int32_t* corners(std::size_t face, int& count) const {
    const std::size_t t = triangles.size() / 3, q = quads.size() / 4;
    if (face < t) {
      count = 3;
      return &triangles[3 * face];
    }
    if (face < t + q) {
      count = 4;
      return &quads[4 * (face - t)];
    }
    count = 2;
    return &edges[2 * (face - t - q)];
  }
  const double* vertex(std::int32_t id) const { return mesh.vertex(static_cast<std::size_t>(id)); }

  Box boxOf(std::size_t face) const {
    int count = 0;
    const std::int32_t* ids = corners(face, count);
    Point lo(vertex(ids[0])[0], vertex(ids[0])[1], vertex(ids[0])[2]), hi = lo;
    for (int k = 1; k < count; ++k) {
      const double* p = vertex(ids[k]);
      lo.set<0>(std::min(lo.get<0>(), p[0]));
      lo.set<1>(std::min(lo.get<1>(), p[1]));
      lo.set<2>(std::min(lo.get<2>(), p[2]));
      hi.set<0>(std::max(hi.get<0>(), p[0]));
      hi.set<1>(std::max(hi.get<1>(), p[1]));
      hi.set<2>(std::max(hi.get<2>(), p[2]));
    }
    return {lo, hi};
  }

  void buildAdjacency() {
    const std::size_t n = mesh.vertexCount();
    aroundStart = LargeArray<std::uint32_t>(n + 1);
    std::fill(aroundStart.data(), aroundStart.data() + n + 1, 0u);
    for (std::int32_t v : triangles) ++aroundStart[static_cast<std::size_t>(v) + 1];
    for (std::int32_t v : quads) ++aroundStart[static_cast<std::size_t>(v) + 1];
    for (std::int32_t v : edges) ++aroundStart[static_cast<std::size_t>(v) + 1];
    for (std::size_t v = 0; v < n; ++v) aroundStart[v + 1] += aroundStart[v];
    aroundFace = LargeArray<std::uint32_t>(aroundStart[n]);
    LargeArray<std::uint32_t> fill(n);
    std::copy(aroundStart.data(), aroundStart.data() + n, fill.data());
    for (std::size_t f = 0; f < faceCount(); ++f) {
      int count = 0;
      const std::int32_t* ids = corners(f, count);
      for (int k = 0; k < count; ++k)
        aroundFace[fill[static_cast<std::size_t>(ids[k])]++] = static_cast<std::uint32_t>(f);
    }
  }

  bool hasVertex(std::size_t face, std::int32_t v) const {
    int count = 0;
    const std::int32_t* ids = corners(face, count);
    for (int k = 0; k < count; ++k)
      if (ids[k] == v) return true;
    return false;
  }

  // From `best`, steps to a neighbouring face while that gets nearer: across the edge where the
  // nearest point lies, or to the faces around the vertex where it lies. On a surface, a nearby
  // hint reaches the nearest face in a step or two, and the final check's cube is then tiny.
  void walk(const double* p, Closest& best) const {
    for (int step = 0; step < 16 && best.kind != ProjectionKind::Face; ++step) {
      const std::size_t from = best.face;
      const auto a = static_cast<std::size_t>(best.vertices[0]);
      const std::int32_t b = best.kind == ProjectionKind::Edge ? best.vertices[1] : -1;
      for (std::uint32_t i = aroundStart[a]; i < aroundStart[a + 1]; ++i) {
        const std::uint32_t f = aroundFace[i];
        if (f == from || (b >= 0 && !hasVertex(f, b))) continue;
        const Closest c = project(p, f);
        if (c.distance < best.distance || (c.distance == best.distance && c.face < best.face))
          best = c;
      }
      if (best.face == from) return;
    }
  }

  Closest project(const double* p, std::size_t face) const {
    int count = 0;
    const std::int32_t* ids = corners(face, count);
    const FaceProjection f =
        count == 2   ? projectOntoSegment(p, vertex(ids[0]), vertex(ids[1]))
        : count == 3 ? projectOntoTriangle(p, vertex(ids[0]), vertex(ids[1]), vertex(ids[2]))
                     : projectOntoQuad(p, vertex(ids[0]), vertex(ids[1]), vertex(ids[2]),
                                       vertex(ids[3]));
    Closest c;
    c.kind = f.kind;
    c.count = f.count;
    for (int k = 0; k < f.count; ++k) {
      c.vertices[k] = ids[f.corners[k]];
      c.weights[k] = f.weights[k];
    }
    c.face = face;
    c.lambda = f.lambda;
    c.mu = f.mu;
    c.distance = f.distance;
    return c;
  }
};

FaceIndex::FaceIndex(const Mesh& mesh) : tree_(std::make_unique<Tree>(mesh)) {
  Tree& t = *tree_;
  if (t.faceCount() == 0)
    throw DataError("mesh " + mesh.name +
                    ": has no faces (edges, triangles or quads) to project onto");
  // Entries and the packing algorithm's scratch in a second arena, freed after the build.
  const auto scratch = std::make_shared<TreeArena>();
  std::vector<Entry, TreeAllocator<Entry>> entries{TreeAllocator<Entry>(scratch)};
  entries.reserve(t.faceCount());
  for (std::size_t f = 0; f < t.faceCount(); ++f)
    entries.emplace_back(t.boxOf(f), static_cast<std::uint32_t>(f));
  t.buildAdjacency();
  // Packing, as in VertexIndex.
  t.rtree = Tree::RTree(entries.begin(), entries.end(), bgi::rstar<16>(), bgi::indexable<Entry>(),
                        bgi::equal_to<Entry>(), t.rtree.get_allocator(),
                        TreeAllocator<Entry>(scratch));
}

FaceIndex::~FaceIndex() = default;
FaceIndex::FaceIndex(FaceIndex&&) noexcept = default;
FaceIndex& FaceIndex::operator=(FaceIndex&&) noexcept = default;

std::size_t FaceIndex::faceCount() const { return tree_->faceCount(); }

std::span<const std::int32_t> FaceIndex::corners(std::size_t face) const {
  assert(face < faceCount());
  int count = 0;
  const std::int32_t* ids = tree_->corners(face, count);
  return {ids, static_cast<std::size_t>(count)};
}

FaceIndex::Closest FaceIndex::closest(const double* xyz, std::size_t hint) const {
  const Tree& t = *tree_;
  const Point query(xyz[0], xyz[1], xyz[2]);
  // An upper bound first: the hint's distance if the hint is near (within twice its size), else
  // the face of the nearest box. Then every face that could be nearer has its box within that
  // distance, so it meets the cube of that half-width around the query.
  Closest best;
  bool bounded = false;
  if (hint < t.faceCount()) {
    best = t.project(xyz, hint);
    const Box box = t.boxOf(hint);
    bounded = best.distance <= 2 * bg::distance(box.min_corner(), box.max_corner());
    if (bounded) t.walk(xyz, best);
  }
  if (!bounded) {
    Entry first;
    [[maybe_unused]] const std::size_t found = t.rtree.query(bgi::nearest(query, 1), &first);
    assert(found == 1);
    const Closest c = t.project(xyz, first.second);
    if (hint >= t.faceCount() || c.distance < best.distance ||
        (c.distance == best.distance && c.face < best.face))
      best = c;
  }
  const std::size_t done = best.face;
  const double r = best.distance;
  const Box cube(Point(xyz[0] - r, xyz[1] - r, xyz[2] - r), Point(xyz[0] + r, xyz[1] + r, xyz[2] + r));
  t.rtree.query(bgi::intersects(cube), boost::make_function_output_iterator([&](const Entry& e) {
                  if (e.second == done) return;
                  if (bg::comparable_distance(query, e.first) > best.distance * best.distance)
                    return; // its box, hence the face, is farther than the best so far
                  const Closest c = t.project(xyz, e.second);
                  if (c.distance < best.distance ||
                      (c.distance == best.distance && c.face < best.face))
                    best = c;
                }));
  return best;
}

} // namespace systole::mesh
