#include "tests/solid-solver/fe/TestMeshes.hpp"

#include "common/fem/GmshMesh.hpp"
#include "common/fem/ReferenceElement.hpp"

#include <gmsh.h>

#include <cmath>
#include <random>

namespace systole::solid::test {

fem::Mesh unitBox(fem::CellType type, double h) {
  using fem::CellType;
  fem::ensureGmsh();
  gmsh::clear();
  gmsh::model::add("box");
  const int dim = fem::dimensionOf(type);
  const int body = dim == 2 ? gmsh::model::occ::addRectangle(0, 0, 0, 1, 1)
                            : gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(dim, {body}, 1);
  gmsh::model::setPhysicalName(dim, 1, "body");
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{dim, body}}, boundary, false, false, false);
  std::vector<int> left, right, bottom;
  for (auto [d, tag] : boundary) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(d, tag, x, y, z);
    if (std::abs(x) < 1e-9) left.push_back(tag);
    if (std::abs(x - 1) < 1e-9) right.push_back(tag);
    if (std::abs(y) < 1e-9) bottom.push_back(tag);
  }
  auto group = [&](const std::vector<int>& tags, int tag, const char* name) {
    gmsh::model::addPhysicalGroup(dim - 1, tags, tag);
    gmsh::model::setPhysicalName(dim - 1, tag, name);
  };
  group(left, 2, "left");
  group(right, 3, "right");
  group(bottom, 4, "bottom");
  std::vector<int> all;
  for (auto [d, tag] : boundary) all.push_back(tag);
  group(all, 5, "boundary");
  const fem::Shape shape = fem::shapeOf(type);
  const bool quads = shape == fem::Shape::Quadrilateral || shape == fem::Shape::Hexahedron;
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", quads ? 1 : 0);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete",
                          type == CellType::Quad8 || type == CellType::Hex20 ? 1 : 0);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  if (shape == fem::Shape::Hexahedron) {
    const int n = static_cast<int>(std::round(1 / h)) + 1;
    gmsh::vectorpair all;
    gmsh::model::getEntities(all, 1);
    for (auto [d, tag] : all) gmsh::model::mesh::setTransfiniteCurve(tag, n);
    gmsh::model::getEntities(all, 2);
    for (auto [d, tag] : all) {
      gmsh::model::mesh::setTransfiniteSurface(tag);
      gmsh::model::mesh::setRecombine(2, tag);
    }
    gmsh::model::mesh::setTransfiniteVolume(body);
  }
  gmsh::model::mesh::generate(dim);
  gmsh::model::mesh::setOrder(fem::degreeOf(type));
  fem::Mesh mesh = fem::meshFromGmshModel("unit box (" + fem::nameOf(type) + ")");
  gmsh::clear();
  if (shape == fem::Shape::Hexahedron || shape == fem::Shape::Quadrilateral) {
    // Move interior vertices, then put the higher-order nodes back where the straight-sided
    // (linear) cell maps their reference points: distorted but valid cells.
    std::vector<char> vertex(mesh.nodeCount(), 0);
    for (const auto& block : mesh.cells)
      for (int c = 0; c < block.size(); ++c)
        for (int a = 0; a < fem::cornerCountOf(block.type); ++a) vertex[block.cell(c)[a]] = 1;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> jitter(-0.15 * h, 0.15 * h);
    for (int node = 0; node < mesh.nodeCount(); ++node) {
      bool interior = vertex[node];
      for (int k = 0; k < dim; ++k) {
        const double x = mesh.coordinates[3 * node + k];
        interior = interior && x > 1e-9 && x < 1 - 1e-9;
      }
      if (!interior) continue;
      for (int k = 0; k < dim; ++k) mesh.coordinates[3 * node + k] += jitter(random);
    }
    for (const auto& block : mesh.cells) {
      const auto& full = fem::ReferenceElement::of(block.type);
      const auto& linear = fem::ReferenceElement::of(fem::linearTypeOf(block.type));
      Eigen::VectorXd N;
      Eigen::MatrixXd dN;
      for (int c = 0; c < block.size(); ++c) {
        const int* nodes = block.cell(c);
        for (int a = linear.nodeCount(); a < full.nodeCount(); ++a) {
          linear.evaluate(full.node(a).data(), N, dN);
          for (int k = 0; k < dim; ++k) {
            double x = 0;
            for (int b = 0; b < linear.nodeCount(); ++b) x += N[b] * mesh.coordinates[3 * nodes[b] + k];
            mesh.coordinates[3 * nodes[a] + k] = x;
          }
        }
      }
    }
  }
  return mesh;
}

namespace {

// The quarter annulus as an OCC surface in the current gmsh model; returns its tag.
int addQuarterAnnulus(double a, double b) {
  const int outer = gmsh::model::occ::addDisk(0, 0, 0, b, b);
  const int inner = gmsh::model::occ::addDisk(0, 0, 0, a, a);
  const int box = gmsh::model::occ::addRectangle(0, 0, 0, b, b);
  gmsh::vectorpair ring, quarter;
  std::vector<gmsh::vectorpair> ringMap, quarterMap;
  gmsh::model::occ::cut({{2, outer}}, {{2, inner}}, ring, ringMap);
  gmsh::model::occ::intersect(ring, {{2, box}}, quarter, quarterMap);
  return quarter[0].second;
}

// Names the boundary entities of (dim, body) by where their centre lies.
void nameTubeBoundary(int dim, int body, double a, double b, double length) {
  gmsh::model::addPhysicalGroup(dim, {body}, 1);
  gmsh::model::setPhysicalName(dim, 1, "wall");
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{dim, body}}, boundary, false, false, false);
  std::vector<int> inner, xSym, ySym, end0, end1;
  for (auto [d, tag] : boundary) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(d, tag, x, y, z);
    if (std::abs(x) < 1e-9) xSym.push_back(tag);
    else if (std::abs(y) < 1e-9) ySym.push_back(tag);
    else if (dim == 3 && std::abs(z) < 1e-9) end0.push_back(tag);
    else if (dim == 3 && std::abs(z - length) < 1e-9) end1.push_back(tag);
    else if (std::hypot(x, y) < 0.5 * (a + b)) inner.push_back(tag);
  }
  auto group = [&](const std::vector<int>& tags, int tag, const char* name) {
    gmsh::model::addPhysicalGroup(dim - 1, tags, tag);
    gmsh::model::setPhysicalName(dim - 1, tag, name);
  };
  group(inner, 2, "inner");
  group(xSym, 3, "symmetry-x");
  group(ySym, 4, "symmetry-y");
  if (dim == 3) {
    group(end0, 5, "end0");
    group(end1, 6, "end1");
  }
}

} // namespace

fem::Mesh quarterAnnulus(double a, double b, double h, int order, bool quads) {
  fem::ensureGmsh();
  gmsh::clear();
  gmsh::model::add("lame");
  const int quarter = addQuarterAnnulus(a, b);
  gmsh::model::occ::synchronize();
  nameTubeBoundary(2, quarter, a, b, 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", quads ? 1 : 0);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 0);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(order);
  fem::Mesh mesh = fem::meshFromGmshModel("quarter annulus h=" + std::to_string(h));
  gmsh::clear();
  return mesh;
}

fem::Mesh quarterTube(double a, double b, double length, double h, int order, bool serendipity) {
  fem::ensureGmsh();
  gmsh::clear();
  gmsh::model::add("tube");
  const int quarter = addQuarterAnnulus(a, b);
  gmsh::vectorpair extruded;
  gmsh::model::occ::extrude({{2, quarter}}, 0, 0, length, extruded, {1}, {}, true);
  gmsh::model::occ::synchronize();
  int body = -1;
  for (auto [d, tag] : extruded)
    if (d == 3) body = tag;
  nameTubeBoundary(3, body, a, b, length);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", serendipity ? 1 : 0);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::model::mesh::generate(3);
  gmsh::model::mesh::setOrder(order);
  fem::Mesh mesh = fem::meshFromGmshModel("quarter tube h=" + std::to_string(h));
  gmsh::clear();
  return mesh;
}

} // namespace systole::solid::test
