#include "tests/coupler/support/GmshMeshes.hpp"

#include <gmsh.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

// gmsh 4.8's 2-D mesher leaks a few kilobytes per mesh (allocated inside libgmsh, never freed
// by gmsh::finalize()). LeakSanitizer calls this hook for its default suppressions, so sanitizer
// runs of the tests report leaks of our own code only.
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }

namespace systole::test {
namespace {

// Runs `build` (which defines geometry and meshes it) in a fresh gmsh session and returns the 2-D
// elements as a Mesh. gmsh 4.8 reports errors by throwing std::string.
mesh::Mesh generate(const std::string& name, const std::function<void()>& build) {
  mesh::Mesh mesh;
  mesh.name = name;
  mesh.owner = "gmsh";
  gmsh::initialize(0, nullptr, false);
  try {
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 0);
    // Delaunay (5), not the default frontal-Delaunay (6): gmsh 4.8's frontal mesher frees memory
    // it did not allocate on curved surfaces (AddressSanitizer stops there).
    gmsh::option::setNumber("Mesh.Algorithm", 5);
    gmsh::option::setNumber("General.NumThreads", 1); // the same mesh on every run
    gmsh::model::add(name);
    build();
    gmsh::model::mesh::removeDuplicateNodes();
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elementTags, nodeTags;
    gmsh::model::mesh::getElements(types, elementTags, nodeTags, 2);
    std::map<std::size_t, std::int32_t> index; // gmsh node tag -> our vertex id
    std::vector<std::size_t> tags;
    std::vector<double> coordinates, parametric;
    gmsh::model::mesh::getNodes(tags, coordinates, parametric, -1, -1, true, false);
    std::map<std::size_t, std::size_t> position;
    for (std::size_t k = 0; k < tags.size(); ++k) position[tags[k]] = k;
    const auto idOf = [&](std::size_t tag) {
      auto [it, inserted] = index.emplace(tag, static_cast<std::int32_t>(index.size()));
      if (inserted) {
        const std::size_t k = position.at(tag);
        mesh.coordinates.insert(mesh.coordinates.end(), &coordinates[3 * k], &coordinates[3 * k + 3]);
      }
      return it->second;
    };
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != 2 && types[t] != 3)
        throw std::runtime_error("gmsh made element type " + std::to_string(types[t]) +
                                 "; only linear triangles (2) and quads (3) expected");
      std::vector<std::int32_t>& faces = types[t] == 2 ? mesh.triangles : mesh.quads;
      for (std::size_t tag : nodeTags[t]) faces.push_back(idOf(tag));
    }
  } catch (const std::string& error) {
    gmsh::finalize();
    throw std::runtime_error("gmsh: " + error);
  } catch (...) {
    gmsh::finalize();
    throw;
  }
  gmsh::finalize();
  return mesh;
}

// Four quarter arcs of the circle of radius r in the plane z = 0, starting at angle `start`.
std::vector<int> circle(double r, double start, double size) {
  namespace geo = gmsh::model::geo;
  const int centre = geo::addPoint(0, 0, 0, size);
  std::vector<int> points, arcs;
  for (int k = 0; k < 4; ++k) {
    const double a = start + k * std::numbers::pi / 2;
    points.push_back(geo::addPoint(r * std::cos(a), r * std::sin(a), 0, size));
  }
  for (int k = 0; k < 4; ++k) arcs.push_back(geo::addCircleArc(points[k], centre, points[(k + 1) % 4]));
  return arcs;
}

} // namespace

mesh::Mesh cylinderQuads(const std::string& name, double radius, double length, int around,
                         int along) {
  if (around % 4 != 0) throw std::invalid_argument("cylinderQuads: around must be a multiple of 4");
  return generate(name, [&] {
    namespace geo = gmsh::model::geo;
    const std::vector<int> arcs = circle(radius, 0.0, 1.0);
    gmsh::vectorpair curves, out;
    for (int a : arcs) {
      geo::mesh::setTransfiniteCurve(a, around / 4 + 1);
      curves.emplace_back(1, a);
    }
    geo::extrude(curves, 0, 0, length, out, {along}, {}, true);
    geo::synchronize();
    gmsh::model::mesh::generate(2);
  });
}

mesh::Mesh cylinderTriangles(const std::string& name, double radius, double length, double size,
                             double startAngle) {
  return generate(name, [&] {
    namespace geo = gmsh::model::geo;
    const std::vector<int> arcs = circle(radius, startAngle, size);
    gmsh::vectorpair curves, out;
    for (int a : arcs) curves.emplace_back(1, a);
    geo::extrude(curves, 0, 0, length, out);
    geo::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMin", size);
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::model::mesh::generate(2);
  });
}

mesh::Mesh sphereTriangles(const std::string& name, double radius, double size) {
  return generate(name, [&] {
    gmsh::model::occ::addSphere(0, 0, 0, radius);
    gmsh::model::occ::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMin", size);
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::model::mesh::generate(2);
  });
}

} // namespace systole::test
