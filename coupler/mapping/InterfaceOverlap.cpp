#include "coupler/mapping/InterfaceOverlap.hpp"

#include "common/Error.hpp"
#include "coupler/mapping/ParallelFor.hpp"
#include "coupler/mesh/FaceIndex.hpp"
#include "coupler/mesh/VertexIndex.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <vector>

namespace systole::mapping {
namespace {

using mesh::FaceIndex;
using mesh::Mesh;

using Vec3 = std::array<double, 3>;

double distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

struct Box {
  Vec3 lo, hi;
  double diagonal() const { return distance(lo.data(), hi.data()); }
  double centre(int d) const { return 0.5 * (lo[d] + hi[d]); }
};

Box boxOf(const Mesh& mesh) {
  Box box{{mesh.coordinates[0], mesh.coordinates[1], mesh.coordinates[2]}, {}};
  box.hi = box.lo;
  for (std::size_t i = 1; i < mesh.vertexCount(); ++i)
    for (int d = 0; d < 3; ++d) {
      box.lo[d] = std::min(box.lo[d], mesh.vertex(i)[d]);
      box.hi[d] = std::max(box.hi[d], mesh.vertex(i)[d]);
    }
  return box;
}

// Largest distance of a point of one box from the other box, both ways: per axis the farthest
// corner coordinate sticks out by max(0, lo_b - lo_a, hi_a - hi_b).
double boxDistance(const Box& a, const Box& b) {
  double ab = 0, ba = 0;
  for (int d = 0; d < 3; ++d) {
    const double outA = std::max({0.0, b.lo[d] - a.lo[d], a.hi[d] - b.hi[d]});
    const double outB = std::max({0.0, a.lo[d] - b.lo[d], b.hi[d] - a.hi[d]});
    ab += outA * outA;
    ba += outB * outB;
  }
  return std::sqrt(std::max(ab, ba));
}

// A candidate correction of the target: x -> scale x, then (mirror >= 0) x_m -> mirrorSum - x_m,
// then + shift.
struct Correction {
  double scale = 1;
  Vec3 shift{};
  int mirror = -1;
  double mirrorSum = 0;
  Vec3 apply(const double* x) const {
    Vec3 y = {scale * x[0], scale * x[1], scale * x[2]};
    if (mirror >= 0) y[mirror] = mirrorSum - y[mirror];
    for (int d = 0; d < 3; ++d) y[d] += shift[d];
    return y;
  }
};

// Largest distance between two of the n points at ids: an edge's length, a face's longest edge
// or diagonal.
double diameter(const Mesh& mesh, const std::int32_t* ids, std::size_t n) {
  double d = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      d = std::max(d, distance(mesh.vertex(ids[a]), mesh.vertex(ids[b])));
  return d;
}

// The target's own size at each vertex: the largest diameter of its faces (0 on none), or for a
// point cloud the distance to the nearest other vertex.
std::vector<double> ownSizes(const Mesh& target) {
  std::vector<double> size(target.vertexCount(), 0.0);
  if (target.hasFaces()) {
    for (const auto& [list, corners] : {std::pair{&target.triangles, 3},
                                        std::pair{&target.quads, 4}, std::pair{&target.edges, 2}})
      for (std::size_t f = 0; f < list->size() / corners; ++f) {
        const std::int32_t* ids = &(*list)[corners * f];
        const double d = diameter(target, ids, corners);
        for (int k = 0; k < corners; ++k) size[ids[k]] = std::max(size[ids[k]], d);
      }
    return size;
  }
  const mesh::VertexIndex vertices(target);
  parallelFor(target.vertexCount(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::vector<std::size_t> near = vertices.nearest(target.vertex(i), 2);
      if (near.size() == 2) size[i] = distance(target.vertex(i), target.vertex(near[1]));
    }
  });
  return size;
}

// The measurement against the source's faces, for the target moved by a correction.
class FaceMeasure {
public:
  FaceMeasure(const Mesh& source, const Mesh& target)
      : source_(source), target_(target), index_(source), ownSize_(ownSizes(target)) {}

  // The worst ratio (ties: the lowest vertex id); once a vertex above `stopAbove` is found, the
  // rest may be skipped.
  Overlap worst(const Correction& move, double stopAbove) const {
    struct Found {
      Overlap overlap;
      std::size_t vertex = 0;
      bool any = false;
    } worst;
    std::mutex merge;
    std::atomic<bool> stop{false};
    parallelFor(target_.vertexCount(), 4096, [&](std::size_t begin, std::size_t end) {
      Found local;
      std::size_t hint = FaceIndex::kNoHint; // consecutive vertices are usually neighbours
      for (std::size_t i = begin; i < end && !stop.load(std::memory_order_relaxed); ++i) {
        const Vec3 p = move.apply(target_.vertex(i));
        const FaceIndex::Closest c = index_.closest(p.data(), hint);
        hint = c.face;
        const auto ids = index_.corners(c.face);
        const double size =
            std::max(diameter(source_, ids.data(), ids.size()), std::abs(move.scale) * ownSize_[i]);
        const double ratio = c.distance / size;
        if (!local.any || ratio > local.overlap.ratio)
          local = {{true, ratio, c.distance, size, p}, i, true};
        if (ratio > stopAbove) stop = true;
      }
      const std::lock_guard lock(merge);
      const double a = local.overlap.ratio, b = worst.overlap.ratio;
      const bool worse = a > b || (a == b && local.vertex < worst.vertex);
      if (local.any && (!worst.any || worse)) worst = local;
    });
    return worst.overlap;
  }

private:
  const Mesh& source_;
  const Mesh& target_;
  FaceIndex index_;
  std::vector<double> ownSize_; ///< per target vertex
};

Overlap boxOverlap(const Box& source, Box target, const Correction& move) {
  for (auto* corner : {&target.lo, &target.hi}) *corner = move.apply(corner->data());
  for (int d = 0; d < 3; ++d)
    if (target.lo[d] > target.hi[d]) std::swap(target.lo[d], target.hi[d]);
  Overlap o;
  o.distance = boxDistance(source, target);
  o.size = std::max(source.diagonal(), target.diagonal());
  o.ratio = o.size > 0 ? o.distance / o.size : 0.0; // two single points: nothing to compare
  return o;
}

std::string named(const Mesh& mesh) {
  return mesh.owner.empty() ? mesh.name : mesh.name + " (participant " + mesh.owner + ")";
}

std::string number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

std::string point(const Vec3& p) {
  std::ostringstream out;
  out.precision(3);
  out << '(' << p[0] << ", " << p[1] << ", " << p[2] << ')';
  return out.str();
}

// The first candidate correction under which the meshes meet, as the likely cause.
std::string likelyCause(const Mesh& source, const Mesh& target, double tolerance,
                        const std::optional<FaceMeasure>& faces) {
  const Box s = boxOf(source), t = boxOf(target);
  // A correction is credible only if the boxes then agree too: shrunk by 1000, any target
  // becomes a speck that may well lie on the source surface somewhere near the origin.
  const auto meets = [&](const Correction& move) {
    return boxOverlap(s, t, move).ratio <= tolerance &&
           (!faces || faces->worst(move, tolerance).ratio <= tolerance);
  };
  const std::string sourceName = named(source), targetName = named(target);
  struct Unit {
    double scale;
    const std::string *inUnit, *inMetres;
    const char* unit;
  };
  // target x scale = source: with scale 1000 the source's numbers are millimetres.
  for (const Unit& u : {Unit{1000, &sourceName, &targetName, "millimetres"},
                        Unit{0.001, &targetName, &sourceName, "millimetres"},
                        Unit{100, &sourceName, &targetName, "centimetres"},
                        Unit{0.01, &targetName, &sourceName, "centimetres"}}) {
    Correction c;
    c.scale = u.scale;
    if (meets(c))
      return "mesh " + *u.inUnit + " seems to be in " + u.unit + " while " + *u.inMetres +
             " is in metres; give both in metres";
  }
  Correction centred;
  double largest = 0;
  for (int d = 0; d < 3; ++d) {
    centred.shift[d] = s.centre(d) - t.centre(d);
    largest = std::max(largest, std::abs(centred.shift[d]));
  }
  // Box centres of two discretizations differ a little even where nothing is shifted: such
  // components print as 0, not as 0.00123 beside the shift of 0.5.
  Vec3 offset;
  for (int d = 0; d < 3; ++d)
    offset[d] = std::abs(centred.shift[d]) < 0.01 * largest ? 0.0 : -centred.shift[d];
  if (meets(centred))
    return "mesh " + targetName + " seems shifted by " + point(offset) + " from " + sourceName +
           "; check the origin of both meshes (or whether each participant couples the right "
           "boundary group)";
  if (faces) {
    const char* axes = "xyz";
    for (int d = 0; d < 3; ++d) {
      Correction mirrored;
      mirrored.mirror = d;
      mirrored.mirrorSum = s.centre(d) + t.centre(d);
      if (meets(mirrored))
        return "mesh " + targetName + " seems mirrored in " + axes[d] + " (" + axes[d] + " -> -" +
               axes[d] + ") relative to " + sourceName + "; check the direction of both solvers' " +
               axes[d] + " axes";
    }
  }
  return "they describe different surfaces: check the boundary group each participant couples";
}

Overlap measured(const Mesh& source, const Mesh& target, const std::optional<FaceMeasure>& faces) {
  return faces ? faces->worst(Correction{}, std::numeric_limits<double>::infinity())
               : boxOverlap(boxOf(source), boxOf(target), Correction{});
}

} // namespace

Overlap measureOverlap(const Mesh& source, const Mesh& target) {
  std::optional<FaceMeasure> faces;
  if (source.hasFaces()) faces.emplace(source, target);
  return measured(source, target, faces);
}

void checkOverlap(const Mesh& source, const Mesh& target, double tolerance,
                  const std::string& context) {
  std::optional<FaceMeasure> faces;
  if (source.hasFaces()) faces.emplace(source, target);
  const Overlap o = measured(source, target, faces);
  if (o.ratio <= tolerance) return;
  std::ostringstream out;
  out << context << (context.empty() ? "" : ": ") << "meshes " << named(source) << " and "
      << named(target) << " do not meet: ";
  if (o.byFaces) {
    out << "vertex " << point(o.where) << " of " << target.name << " is " << number(o.distance)
        << " m from the faces of " << source.name << ", " << number(o.ratio)
        << " times the local mesh size " << number(o.size) << " m";
  } else {
    const Box s = boxOf(source), t = boxOf(target);
    out << "their bounding boxes " << point(s.lo) << ".." << point(s.hi) << " and " << point(t.lo)
        << ".." << point(t.hi) << " lie up to " << number(o.distance) << " m apart, "
        << number(o.ratio) << " times the larger diagonal " << number(o.size) << " m";
  }
  out << " (allowed: " << number(tolerance) << "); likely cause: "
      << likelyCause(source, target, tolerance, faces)
      << "; if the gap is by design, set check-overlap: {tolerance: F} (or false) on this exchange";
  throw DataError(out.str());
}

} // namespace systole::mapping
