// 2D interfaces: meshes whose faces are edges (polylines in the z = 0 plane) work wherever faces
// are needed: nearest projection (exact for linear fields, second order on a curve), conservative
// totals, scaled-consistent integrals and pressure-to-force per unit depth.
#include "common/Error.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/mapping/PressureToForce.hpp"
#include "coupler/mesh/VertexAreas.hpp"
#include "tests/coupler/support/Fields.hpp"
#include "tests/coupler/support/Polylines.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

using namespace systole;
using Catch::Matchers::Contains;
using config::MappingConstraint;
using config::MappingMethod;

namespace {

config::MappingSettings with(MappingConstraint constraint) {
  config::MappingSettings s;
  s.constraint = constraint;
  return s;
}

std::vector<double> mapped(const mesh::Mesh& source, const mesh::Mesh& target,
                           const std::vector<double>& in, int dimension,
                           MappingConstraint constraint = MappingConstraint::Consistent,
                           MappingMethod method = MappingMethod::NearestProjection) {
  auto mapping = mapping::makeMapping(method, with(constraint));
  mapping->compute(source, target);
  std::vector<double> out(dimension * target.vertexCount(), 1e300);
  mapping->map(in, out, dimension);
  return out;
}

// The point of the polyline `m` nearest to p, by brute force over its edges (independent of
// FaceIndex and FaceProjection).
std::array<double, 3> nearestOn(const mesh::Mesh& m, const double* p) {
  std::array<double, 3> best{};
  double bestDistance = 1e300;
  for (std::size_t e = 0; e < m.edges.size() / 2; ++e) {
    const double *a = m.vertex(m.edges[2 * e]), *b = m.vertex(m.edges[2 * e + 1]);
    double ab[3], ap[3], abab = 0, apab = 0;
    for (int k = 0; k < 3; ++k) {
      ab[k] = b[k] - a[k];
      ap[k] = p[k] - a[k];
      abab += ab[k] * ab[k];
      apab += ap[k] * ab[k];
    }
    const double t = std::clamp(apab / abab, 0.0, 1.0);
    double d = 0;
    std::array<double, 3> x;
    for (int k = 0; k < 3; ++k) {
      x[k] = a[k] + t * ab[k];
      d += (x[k] - p[k]) * (x[k] - p[k]);
    }
    if (d < bestDistance) {
      bestDistance = d;
      best = x;
    }
  }
  return best;
}

double linear(double x, double y, double z) { return 1.5 + 2 * x - 3 * y + 0.5 * z; }

constexpr double kFrom = 0.2, kTo = 2.6; // an arc of the unit circle, not symmetric about an axis

} // namespace

TEST_CASE("nearest projection on edges: linear fields exactly, smooth ones at second order",
          "[mapping][edges]") {
  // Two discretizations of the same arc that share only their end points.
  const mesh::Mesh source = test::arcEdges("Fluid-Flag", 1.0, kFrom, kTo, 40);
  const mesh::Mesh target = test::arcEdges("Solid-Flag", 1.0, kFrom, kTo, 57);
  const std::vector<double> out = mapped(source, target, test::sample(source, linear), 1);
  // The target vertices lie on the circle, off the source's chords: the exact answer is the
  // field at their nearest point of the source polyline.
  const std::vector<double> onArc = test::sample(target, linear);
  double offChord = 0;
  for (std::size_t i = 0; i < target.vertexCount(); ++i) {
    const auto x = nearestOn(source, target.vertex(i));
    CHECK(out[i] == Approx(linear(x[0], x[1], x[2])).epsilon(1e-13));
    offChord = std::max(offChord, std::abs(out[i] - onArc[i]));
  }
  CHECK(offChord > 1e-4); // so the check above did not compare a field with itself

  // On a straight line the nearest points are the vertices: linear fields exactly, vectors too.
  const mesh::Mesh lineSource = test::lineEdges("Fluid-Wall", 0.0, 2.0, 0.5, 40);
  const mesh::Mesh lineTarget = test::lineEdges("Solid-Wall", 0.0, 2.0, 0.5, 57);
  const std::vector<double> exact = test::sample(lineTarget, linear, 3);
  CHECK(test::maxDifference(mapped(lineSource, lineTarget, test::sample(lineSource, linear, 3), 3),
                            exact) < 1e-13);

  // A smooth field: the error at the target vertices (interpolation along the chord and the
  // chord's offset from the arc, both O(h^2)) falls by 4 per halving of h.
  std::vector<double> errors, spacings;
  for (int n : {40, 80, 160}) {
    const mesh::Mesh s = test::arcEdges("Fluid-Flag", 1.0, kFrom, kTo, n);
    const mesh::Mesh t = test::arcEdges("Solid-Flag", 1.0, kFrom, kTo, n * 57 / 40);
    errors.push_back(test::maxDifference(mapped(s, t, test::sample(s, test::smooth), 1),
                                         test::sample(t, test::smooth)));
    spacings.push_back((kTo - kFrom) / n);
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = test::orderOf(spacings[k], errors[k], spacings[k + 1], errors[k + 1]);
    INFO("h " << spacings[k] << " -> " << spacings[k + 1] << ": error " << errors[k] << " -> "
              << errors[k + 1] << ", order " << order);
    CHECK(order > 1.8);
    CHECK(order < 2.3);
  }
}

TEST_CASE("conservative nearest projection onto edges keeps totals", "[mapping][edges]") {
  const mesh::Mesh coarse = test::circleEdges("Solid-Wall", 1.0, 40, 0.05);
  const mesh::Mesh fine = test::circleEdges("Fluid-Wall", 1.0, 57, 0.3);
  const auto force = [](double x, double y, double) { return 1e3 * (0.3 + std::sin(3 * x + y)); };
  for (const auto& [source, target] : {std::pair{&fine, &coarse}, std::pair{&coarse, &fine}}) {
    INFO(source->name << " -> " << target->name);
    for (int dimension : {1, 3}) {
      const std::vector<double> in = test::sample(*source, force, dimension);
      const std::vector<double> out =
          mapped(*source, *target, in, dimension, MappingConstraint::Conservative);
      for (int k = 0; k < dimension; ++k) {
        const double total = test::sumOf(in, dimension, k);
        CHECK(std::abs(test::sumOf(out, dimension, k) - total) <= 1e-12 * std::abs(total));
      }
    }
  }
}

TEST_CASE("scaled-consistent on edges keeps the line integral", "[mapping][edges]") {
  const mesh::Mesh source = test::arcEdges("Fluid-Flag", 1.0, kFrom, kTo, 40);
  const mesh::Mesh target = test::arcEdges("Solid-Flag", 1.0, kFrom, kTo, 57);
  const std::vector<double> in = test::sample(source, test::smooth);
  const std::vector<double> out =
      mapped(source, target, in, 1, MappingConstraint::ScaledConsistent);
  const std::vector<double> as = mesh::vertexAreas(source), at = mesh::vertexAreas(target);
  double is = 0, it = 0, length = 0;
  for (std::size_t i = 0; i < in.size(); ++i) is += as[i] * in[i];
  for (std::size_t i = 0; i < out.size(); ++i) {
    it += at[i] * out[i];
    length += at[i];
  }
  CHECK(it == Approx(is).epsilon(1e-13));
  // The lumped areas are lengths: the target polygon's, just below the arc's (kTo - kFrom).
  CHECK(length == Approx(57 * 2 * std::sin((kTo - kFrom) / 114)).epsilon(1e-13));
  CHECK(test::maxDifference(out, test::sample(target, test::smooth)) < 5e-3);
}

TEST_CASE("pressure to force on a closed polygon: per unit depth, oriented by the edges",
          "[mapping][edges]") {
  // The fluid inside the circle, its boundary counter-clockwise: normals point out, into the wall.
  const int n = 40;
  const double radius = 0.5, cx = 0.3, cy = -0.2;
  const mesh::Mesh fluid = test::circleEdges("Fluid-Wall", radius, n, 0.1, false, cx, cy);
  const mapping::PressureToForce convert(fluid);
  std::vector<double> force(3 * n);

  // Constant pressure: the normals of a closed polygon cancel, so no net force.
  convert.apply(std::vector<double>(n, 1.3e4), force);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(test::sumOf(force, 3, k)) < 1e-11 * 1.3e4);
  // And each nodal force points outwards: half of each adjacent edge's normal (length L = 2 R
  // sin(pi/n), at pi/n from the radius), so p L cos(pi/n) = p R sin(2 pi/n) along the radius.
  for (int i = 0; i < n; ++i) {
    const double* x = fluid.vertex(i);
    const double outward = (force[3 * i] * (x[0] - cx) + force[3 * i + 1] * (x[1] - cy)) / radius;
    const double along = (-force[3 * i] * (x[1] - cy) + force[3 * i + 1] * (x[0] - cx)) / radius;
    CHECK(outward == Approx(1.3e4 * radius * std::sin(2 * std::numbers::pi / n)));
    CHECK(along == Approx(0).margin(1e-10 * 1.3e4));
  }

  // p = p0 + g . x: along each edge p is linear, so the nodal forces integrate it exactly:
  // sum F = closed integral of p n ds = integral of grad p over the polygon = g A.
  const double g[] = {2.0e3, -5.0e2}, p0 = 1.0e4;
  std::vector<double> pressure(n);
  for (int i = 0; i < n; ++i) pressure[i] = p0 + g[0] * fluid.vertex(i)[0] + g[1] * fluid.vertex(i)[1];
  convert.apply(pressure, force);
  const double polygonArea = 0.5 * n * radius * radius * std::sin(2 * std::numbers::pi / n);
  CHECK(test::sumOf(force, 3, 0) == Approx(g[0] * polygonArea).epsilon(1e-12));
  CHECK(test::sumOf(force, 3, 1) == Approx(g[1] * polygonArea).epsilon(1e-12));
  CHECK(test::sumOf(force, 3, 2) == 0.0);
  // Reversing the edges (clockwise) flips every force.
  const mesh::Mesh reversed = test::circleEdges("Fluid-Wall", radius, n, 0.1, true, cx, cy);
  std::vector<double> flipped(3 * n);
  std::vector<double> reversedPressure(n);
  for (int i = 0; i < n; ++i)
    reversedPressure[i] = p0 + g[0] * reversed.vertex(i)[0] + g[1] * reversed.vertex(i)[1];
  mapping::PressureToForce(reversed).apply(reversedPressure, flipped);
  CHECK(test::sumOf(flipped, 3, 0) == Approx(-g[0] * polygonArea).epsilon(1e-12));

  // Carried to the wall's own, non-matching polygon by the conservative mapping, unchanged.
  const mesh::Mesh wall = test::circleEdges("Solid-Wall", radius, 57, 0.4, false, cx, cy);
  const std::vector<double> onWall = mapped(fluid, wall, force, 3, MappingConstraint::Conservative);
  CHECK(test::sumOf(onWall, 3, 0) == Approx(g[0] * polygonArea).epsilon(1e-12));
  CHECK(test::sumOf(onWall, 3, 1) == Approx(g[1] * polygonArea).epsilon(1e-12));
}

TEST_CASE("meshes without edges name the 2D remedy", "[mapping][edges]") {
  const mesh::Mesh edges = test::arcEdges("Fluid-Flag", 1.0, kFrom, kTo, 10);
  mesh::Mesh cloud = edges;
  cloud.name = "Solid-Flag";
  cloud.owner = "Solid";
  cloud.edges.clear();
  CHECK_THROWS_WITH(mapped(cloud, edges, std::vector<double>(11, 1.0), 1),
                    "mesh Solid-Flag of participant Solid has no faces, but nearest-projection "
                    "projects the target vertices onto the source's faces; send its edges (2D), "
                    "triangles or quads, or use nearest-neighbor");
  CHECK_THROWS_WITH(mapped(edges, cloud, std::vector<double>(11, 1.0), 1,
                           MappingConstraint::ScaledConsistent, MappingMethod::NearestNeighbor),
                    "mesh Solid-Flag of participant Solid has no faces, but constraint "
                    "scaled-consistent integrates over the surface; send its edges (2D), triangles "
                    "or quads, or use constraint: consistent");
  CHECK_THROWS_WITH(mapping::PressureToForce(cloud),
                    "mesh Solid-Flag of participant Solid has no faces, but convert: "
                    "pressure-to-force needs face areas; send its edges (2D), triangles or quads");
}
