#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "common/fem/GmshSession.hpp"

#include <gmsh.h>

#include <cmath>
#include <string>
#include <vector>

namespace systole::fluid::ns::test {
namespace {

// A fresh gmsh (default options: each mesh alone), an empty model.
void start() {
  fem::restartGmsh();
  gmsh::model::add("fluid-test");
}

FluidMesh finish(int dim) {
  gmsh::model::mesh::generate(dim);
  return fromGmshModel("test mesh");
}

// Boundary entities of the single surface/volume, grouped by a classifier of their bounding box.
template <class Classify>
void groupBoundary(int dim, Classify classify) {
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, dim - 1);
  std::map<std::string, std::vector<int>> groups;
  for (const auto& [d, tag] : entities) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, tag, x0, y0, z0, x1, y1, z1);
    groups[classify(x0, y0, z0, x1, y1, z1)].push_back(tag);
  }
  for (const auto& [name, tags] : groups) {
    const int group = gmsh::model::addPhysicalGroup(dim - 1, tags);
    gmsh::model::setPhysicalName(dim - 1, group, name);
  }
  gmsh::vectorpair domains;
  gmsh::model::getEntities(domains, dim);
  std::vector<int> tags;
  for (const auto& [d, tag] : domains) tags.push_back(tag);
  gmsh::model::setPhysicalName(dim, gmsh::model::addPhysicalGroup(dim, tags), "fluid");
}

void sizeNearCurves(const std::vector<int>& curves, double near, double far, double distance) {
  gmsh::model::mesh::field::add("Distance", 1);
  std::vector<double> list(curves.begin(), curves.end());
  gmsh::model::mesh::field::setNumbers(1, "CurvesList", list);
  gmsh::model::mesh::field::setNumber(1, "NumPointsPerCurve", 200);
  gmsh::model::mesh::field::add("Threshold", 2);
  gmsh::model::mesh::field::setNumber(2, "InField", 1);
  gmsh::model::mesh::field::setNumber(2, "SizeMin", near);
  gmsh::model::mesh::field::setNumber(2, "SizeMax", far);
  gmsh::model::mesh::field::setNumber(2, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(2, "DistMax", distance);
  gmsh::model::mesh::field::setAsBackgroundMesh(2);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

std::string channelSide(double x0, double y0, double x1, double y1, double length, double height) {
  const double eps = 1e-4;
  if (x1 < eps) return "inlet";
  if (x0 > length - eps) return "outlet";
  if (y1 < eps || y0 > height - eps) return "walls";
  return "";
}

} // namespace

FluidMesh channel2d(double length, double height, double size) {
  start();
  gmsh::model::occ::addRectangle(0, 0, 0, length, height);
  gmsh::model::occ::synchronize();
  groupBoundary(2, [&](double x0, double, double, double x1, double y1, double) {
    const double eps = 1e-4;
    if (x1 < eps) return std::string("inlet");
    if (x0 > length - eps) return std::string("outlet");
    return std::string(y1 < eps ? "bottom" : "top");
  });
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  return finish(2);
}

static FluidMesh obstacleChannel(double length, bool bar, double far, double near) {
  start();
  const int rectangle = gmsh::model::occ::addRectangle(0, 0, 0, length, 0.41);
  const int disk = gmsh::model::occ::addDisk(0.2, 0.2, 0, 0.05, 0.05);
  gmsh::vectorpair tools{{2, disk}};
  if (bar) {
    // The bar starts inside the cylinder, so the union has the cylinder–bar junction exactly.
    const double x0 = 0.2 + std::sqrt(0.05 * 0.05 - 0.01 * 0.01) - 0.01;
    tools.push_back({2, gmsh::model::occ::addRectangle(x0, 0.19, 0, 0.6 - x0, 0.02)});
  }
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::cut({{2, rectangle}}, tools, out, map);
  gmsh::model::occ::synchronize();
  std::vector<int> obstacle;
  groupBoundary(2, [&](double x0, double y0, double, double x1, double y1, double) {
    std::string side = channelSide(x0, y0, x1, y1, length, 0.41);
    if (!side.empty()) return side;
    // The bar's edges reach x > 0.25; the cylinder's arcs do not.
    return std::string(bar && x1 > 0.2501 ? "bar" : "cylinder");
  });
  gmsh::vectorpair curves;
  gmsh::model::getEntities(curves, 1);
  for (const auto& [d, tag] : curves) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, tag, x0, y0, z0, x1, y1, z1);
    if (channelSide(x0, y0, x1, y1, length, 0.41).empty()) obstacle.push_back(tag);
  }
  sizeNearCurves(obstacle, near, far, 0.15);
  return finish(2);
}

FluidMesh cylinderChannel(double far, double near) { return obstacleChannel(2.2, false, far, near); }
FluidMesh turekHronChannel(double far, double near) { return obstacleChannel(2.5, true, far, near); }

FluidMesh pipe3d(double radius, double length, double size) {
  start();
  gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, length, radius);
  gmsh::model::occ::synchronize();
  groupBoundary(3, [&](double, double, double z0, double, double, double z1) {
    const double eps = 1e-4;
    if (z1 < eps) return std::string("inlet");
    if (z0 > length - eps) return std::string("outlet");
    return std::string("wall");
  });
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", size);
  return finish(3);
}

FluidMesh box(int dim, double size) {
  start();
  if (dim == 2) gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  else gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
  gmsh::model::occ::synchronize();
  groupBoundary(dim, [](double, double, double, double, double, double) {
    return std::string("wall");
  });
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  return finish(dim);
}

} // namespace systole::fluid::ns::test
