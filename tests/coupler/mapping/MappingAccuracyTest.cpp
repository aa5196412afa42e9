// Accuracy on non-matching gmsh meshes of a cylinder wall: constant and linear fields are kept
// exactly, and the error on a smooth field falls at each method's order under refinement.
#include "coupler/mapping/MappingFactory.hpp"
#include "tests/coupler/support/Fields.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace systole;
using config::MappingMethod;

namespace {

config::MappingSettings tps() { return {}; } // thin-plate spline + linear polynomial, consistent

// Source: quads, `around` x around/4 on a cylinder of radius 1, length 2 (spacing h = 2 pi /
// around); target: triangles of about the same spacing, not matching.
struct Pair {
  mesh::Mesh source, target;
  double h;
};
Pair cylinders(int around) {
  const double h = 2 * std::numbers::pi / around;
  return {test::cylinderQuads("Fluid-Wall", 1.0, 2.0, around, around / 3),
          test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.9 * h), h};
}

// Source and target: unstructured triangles on a sphere of radius 1, spacing h and 0.85 h.
Pair spheres(double h) {
  return {test::sphereTriangles("Fluid-Wall", 1.0, h), test::sphereTriangles("Solid-Wall", 1.0, 0.85 * h), h};
}

struct Errors {
  double max = 0, rms = 0; ///< over the target's vertices
};

Errors mappingErrors(MappingMethod method, const config::MappingSettings& settings, const Pair& p,
                     const test::Field& f) {
  auto mapping = mapping::makeMapping(method, settings);
  mapping->compute(p.source, p.target);
  const std::vector<double> in = test::sample(p.source, f);
  std::vector<double> out(p.target.vertexCount());
  mapping->map(in, out, 1);
  const std::vector<double> exact = test::sample(p.target, f);
  Errors e;
  for (std::size_t i = 0; i < out.size(); ++i) {
    e.max = std::max(e.max, std::abs(out[i] - exact[i]));
    e.rms += (out[i] - exact[i]) * (out[i] - exact[i]);
  }
  e.rms = std::sqrt(e.rms / static_cast<double>(out.size()));
  return e;
}

double mappingError(MappingMethod method, const config::MappingSettings& settings, const Pair& p,
                    const test::Field& f) {
  return mappingErrors(method, settings, p, f).max;
}

} // namespace

TEST_CASE("consistent mappings keep constant and linear fields", "[mapping][accuracy]") {
  const Pair p = cylinders(24);
  const auto constant = [](double, double, double) { return 3.25; };
  const auto linear = [](double x, double y, double z) { return 1.5 - 2 * x + 0.75 * y + 3 * z; };
  // Nearest-neighbor keeps constants only.
  CHECK(mappingError(MappingMethod::NearestNeighbor, {}, p, constant) == 0.0);
  for (auto method : {MappingMethod::NearestProjection, MappingMethod::RbfGlobal, MappingMethod::RbfPum}) {
    INFO("method " << static_cast<int>(method));
    CHECK(mappingError(method, tps(), p, constant) < 1e-12);
    // Nearest projection onto the faces: exact up to the target's distance off the faces,
    // which the linear field sees (chord error); so exact on the faces' planes: checked with
    // a field that is linear along the wall, z only.
    const auto along = [](double, double, double z) { return 1.5 + 3 * z; };
    CHECK(mappingError(method, tps(), p, along) < 1e-11);
    if (method != MappingMethod::NearestProjection) CHECK(mappingError(method, tps(), p, linear) < 1e-10);
  }
  config::MappingSettings wendland;
  wendland.basis = config::RbfBasis::WendlandC2;
  wendland.supportRadius = 0.8;
  CHECK(mappingError(MappingMethod::RbfGlobal, wendland, p, linear) < 1e-10);
  CHECK(mappingError(MappingMethod::RbfPum, wendland, p, linear) < 1e-10);
}

// Least-squares slope of log(error) against log(spacing).
double fittedOrder(const std::vector<double>& h, const std::vector<double>& e) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    mx += std::log(h[i]) / h.size();
    my += std::log(e[i]) / h.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    sxy += (std::log(h[i]) - mx) * (std::log(e[i]) - my);
    sxx += (std::log(h[i]) - mx) * (std::log(h[i]) - mx);
  }
  return sxy / sxx;
}

TEST_CASE("error on a smooth field falls at the expected order", "[mapping][accuracy]") {
  // Error of f = sin(2x + 0.5) cos(1.5y) + exp(z / 2) at three resolutions, each twice as fine
  // as the one before. The order asserted is that of the root-mean-square error over the target
  // vertices (least-squares slope over the three); the largest error, which on unstructured
  // meshes jumps with single unlucky vertices, must fall too. Bounds: the expected order less a
  // margin. Thin-plate splines (rbf-*) with the linear polynomial.
  struct Case {
    const char* surface;
    MappingMethod method;
    const char* name;
    double order;
    std::vector<double> resolutions; // cylinder: quads around; sphere: edge length
  };
  const std::vector<Case> cases = {
      // Cylinder wall, quads -> triangles (open ends).
      {"cylinder", MappingMethod::NearestNeighbor, "nearest-neighbor", 0.8, {24, 48, 96}},
      {"cylinder", MappingMethod::NearestProjection, "nearest-projection", 1.8, {24, 48, 96}},
      // A global thin-plate spline converges faster than h^2 in the mean; near the open ends
      // its largest error only about as h^2.
      {"cylinder", MappingMethod::RbfGlobal, "rbf-global", 2.5, {12, 24, 48}},
      {"cylinder", MappingMethod::RbfPum, "rbf-pum", 2.0, {48, 96, 192}},
      // Sphere, triangles -> triangles (closed: no boundary).
      {"sphere", MappingMethod::NearestProjection, "nearest-projection", 1.8, {0.2, 0.1, 0.05}},
      {"sphere", MappingMethod::RbfGlobal, "rbf-global", 3.5, {0.4, 0.2, 0.1}},
      {"sphere", MappingMethod::RbfPum, "rbf-pum", 1.7, {0.2, 0.1, 0.05}},
  };
  for (const Case& c : cases) {
    std::vector<double> h, rms, max;
    for (double r : c.resolutions) {
      const Pair p = std::string(c.surface) == "sphere" ? spheres(r) : cylinders(static_cast<int>(r));
      const Errors e = mappingErrors(c.method, tps(), p, test::smooth);
      h.push_back(p.h);
      rms.push_back(e.rms);
      max.push_back(e.max);
    }
    const double order = fittedOrder(h, rms);
    INFO(c.name << " on the " << c.surface << ": rms errors " << rms[0] << ", " << rms[1] << ", "
                << rms[2] << " (order " << order << "); max errors " << max[0] << ", " << max[1]
                << ", " << max[2] << " (order " << fittedOrder(h, max) << ")");
    CHECK(order >= c.order);
    CHECK(rms[2] < rms[1]);
    CHECK(rms[1] < rms[0]);
    CHECK(max[2] < max[0]);
  }
}
