#include "coupler/mesh/Mesh.hpp"

#include "common/Error.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <sstream>
#include <string_view>

namespace systole::mesh {
namespace {

// Relative to the squared bounding-box diagonal. Rounding in the cross product of two edge
// vectors is ~1e-16 of diag^2 (more for meshes far from the origin); real faces of any mesh a
// participant can send are many orders larger, so this only catches faces that are flat by design
// or by a bug (collinear vertices).
constexpr double kZeroAreaTolerance = 1e-12;
// Relative to the bounding-box diagonal. Exactly coincident vertices are rejected before, so an
// edge this short joins two vertices that differ by rounding (~1e-16 of their coordinates): a
// collapsed edge, not a fine mesh (10^12 edges would be needed to make real ones this short).
constexpr double kZeroLengthTolerance = 1e-12;

using Vec3 = std::array<double, 3>;

Vec3 point(const Mesh& mesh, std::int32_t id) {
  const double* p = mesh.vertex(static_cast<std::size_t>(id));
  return {p[0], p[1], p[2]};
}
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

[[noreturn]] void fail(const Mesh& mesh, const std::string& what) {
  std::ostringstream out;
  out << "mesh " << mesh.name;
  if (!mesh.owner.empty()) out << " of participant " << mesh.owner;
  out << ": " << what;
  throw DataError(out.str());
}

std::string coordinatesOf(const double* p) {
  std::ostringstream out;
  out << '(' << p[0] << ", " << p[1] << ", " << p[2] << ')';
  return out.str();
}

double boundingBoxDiagonal(const Mesh& mesh) {
  Vec3 lo = point(mesh, 0), hi = lo;
  for (std::size_t i = 1; i < mesh.vertexCount(); ++i) {
    const double* p = mesh.vertex(i);
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  return norm(minus(hi, lo));
}

// Ids of face f of a list with `corners` ids per face, as text "ids 3, 4, 5".
std::string idsOf(const std::vector<std::int32_t>& list, std::size_t f, int corners) {
  std::ostringstream out;
  out << "ids ";
  for (int c = 0; c < corners; ++c) out << (c ? ", " : "") << list[f * corners + c];
  return out.str();
}

void checkIds(const Mesh& mesh, const std::vector<std::int32_t>& list, int corners,
              std::string_view kind) {
  if (list.size() % corners != 0) {
    std::ostringstream out;
    out << "the " << kind << " list has " << list.size() << " vertex ids, not a multiple of "
        << corners << " (" << corners << " ids per " << kind << ")";
    fail(mesh, out.str());
  }
  const auto count = static_cast<std::int64_t>(mesh.vertexCount());
  for (std::size_t f = 0; f < list.size() / corners; ++f) {
    for (int c = 0; c < corners; ++c) {
      const std::int32_t id = list[f * corners + c];
      if (id < 0 || id >= count) {
        std::ostringstream out;
        out << kind << ' ' << f << " refers to vertex " << id << ", but the mesh has " << count
            << " vertices (ids 0.." << count - 1 << ")";
        fail(mesh, out.str());
      }
      for (int other = 0; other < c; ++other) {
        if (list[f * corners + other] == id) {
          std::ostringstream out;
          out << kind << ' ' << f << " repeats vertex " << id << " (" << idsOf(list, f, corners)
              << "); " << (corners == 2 ? "an edge needs two" : "a face needs")
              << " distinct vertices";
          fail(mesh, out.str());
        }
      }
    }
  }
}

// Area of a triangle; for a quad the norm of its vector area, (diagonal x diagonal) / 2, which is
// the area of a planar quad and near zero for a collapsed or bow-tie one.
double faceArea(const Mesh& mesh, const std::int32_t* ids, int corners) {
  if (corners == 3) {
    const Vec3 a = point(mesh, ids[0]);
    return 0.5 * norm(cross(minus(point(mesh, ids[1]), a), minus(point(mesh, ids[2]), a)));
  }
  return 0.5 * norm(cross(minus(point(mesh, ids[2]), point(mesh, ids[0])),
                          minus(point(mesh, ids[3]), point(mesh, ids[1]))));
}

void checkAreas(const Mesh& mesh, const std::vector<std::int32_t>& list, int corners,
                std::string_view kind, double minimumArea) {
  for (std::size_t f = 0; f < list.size() / corners; ++f) {
    const double area = faceArea(mesh, &list[f * corners], corners);
    if (!(area > minimumArea)) {
      std::ostringstream out;
      out << kind << ' ' << f << " has zero area (" << idsOf(list, f, corners)
          << "); its vertices are collinear or collapsed";
      fail(mesh, out.str());
    }
  }
}

void checkLengths(const Mesh& mesh, double minimumLength) {
  for (std::size_t e = 0; e < mesh.edges.size() / 2; ++e) {
    const double length =
        norm(minus(point(mesh, mesh.edges[2 * e + 1]), point(mesh, mesh.edges[2 * e])));
    if (!(length > minimumLength)) {
      std::ostringstream out;
      out << "edge " << e << " has zero length (" << idsOf(mesh.edges, e, 2)
          << "); its vertices are collapsed";
      fail(mesh, out.str());
    }
  }
}

// Exactly coincident vertices sort next to each other in lexicographic (x, y, z) order, so one
// sort finds them all, O(n log n) without any neighbour search. Reports the pair a scan in id order
// would meet first: the smallest id that has a twin, and its smallest twin.
void checkDuplicates(const Mesh& mesh) {
  std::vector<std::uint32_t> order(mesh.vertexCount());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  const double* c = mesh.coordinates.data();
  std::sort(order.begin(), order.end(), [c](std::uint32_t a, std::uint32_t b) {
    const double *p = c + 3 * std::size_t{a}, *q = c + 3 * std::size_t{b};
    if (p[0] != q[0]) return p[0] < q[0];
    if (p[1] != q[1]) return p[1] < q[1];
    if (p[2] != q[2]) return p[2] < q[2];
    return a < b;
  });
  const auto same = [c](std::uint32_t a, std::uint32_t b) {
    const double *p = c + 3 * std::size_t{a}, *q = c + 3 * std::size_t{b};
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  };
  std::size_t first = order.size(), twin = 0;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    // Within a run of equal positions ids ascend, so the run's first two are its smallest ids.
    if (same(order[k], order[k + 1]) && order[k] < first) {
      first = order[k];
      twin = order[k + 1];
    }
    while (k + 1 < order.size() && same(order[k], order[k + 1])) ++k;
  }
  if (first == order.size()) return;
  std::ostringstream out;
  out << "vertices " << first << " and " << twin << " coincide at "
      << coordinatesOf(mesh.vertex(first)) << "; send each vertex once";
  fail(mesh, out.str());
}

} // namespace

std::size_t Mesh::vertexCount() const { return coordinates.size() / 3; }

bool Mesh::hasFaces() const { return !triangles.empty() || !quads.empty() || !edges.empty(); }

const double* Mesh::vertex(std::size_t i) const {
  assert(i < vertexCount());
  return coordinates.data() + 3 * i;
}

void Mesh::validate() const {
  if (coordinates.empty()) fail(*this, "the mesh is empty (no vertices); send at least one vertex");
  if (coordinates.size() % 3 != 0) {
    std::ostringstream out;
    out << coordinates.size() << " coordinates is not a multiple of 3 (x, y, z per vertex)";
    fail(*this, out.str());
  }
  for (std::size_t i = 0; i < vertexCount(); ++i) {
    const double* p = vertex(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      fail(*this,
           "vertex " + std::to_string(i) + " has a non-finite coordinate " + coordinatesOf(p));
  }
  // Before faces: a duplicated vertex also makes its faces look degenerate, and the duplicate is
  // the root cause to report.
  checkDuplicates(*this);
  checkIds(*this, triangles, 3, "triangle");
  checkIds(*this, quads, 4, "quad");
  checkIds(*this, edges, 2, "edge");
  if (!hasFaces()) return;
  const double diagonal = boundingBoxDiagonal(*this);
  const double minimumArea = kZeroAreaTolerance * diagonal * diagonal;
  checkAreas(*this, triangles, 3, "triangle", minimumArea);
  checkAreas(*this, quads, 4, "quad", minimumArea);
  checkLengths(*this, kZeroLengthTolerance * diagonal);
}

} // namespace systole::mesh
