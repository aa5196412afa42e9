#include "fluid-solver/ns/FluidMesh.hpp"

#include "common/Error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <set>
#include <unordered_map>

namespace systole::fluid::ns {

const std::vector<std::array<int, 3>>& FluidMesh::boundary(const std::string& group) const {
  const auto found = boundaries.find(group);
  if (found != boundaries.end()) return found->second;
  std::string known;
  for (const auto& [name, facets] : boundaries) known += (known.empty() ? "" : ", ") + name;
  throw ConfigError(source + ": no boundary physical group '" + group + "' (of dimension " +
                    std::to_string(dim - 1) + "); the mesh has: " +
                    (known.empty() ? "none" : known) + ". Name the group in the .geo file or fix "
                    "the scene");
}

std::vector<int> FluidMesh::boundaryVertices(const std::string& group) const {
  std::set<int> vertices;
  for (const auto& facet : boundary(group))
    for (int k = 0; k < dim; ++k) vertices.insert(facet[k]);
  return {vertices.begin(), vertices.end()};
}

namespace {

// gmsh element types: 2 Tri3, 9 Tri6, 4 Tet4, 11 Tet10, 1 Line2, 8 Line3.
int simplexDimension(int type) {
  switch (type) {
  case 1: case 8: return 1;
  case 2: case 9: return 2;
  case 4: case 11: return 3;
  default: return 0;
  }
}

FluidMesh convert(const std::string& source) {
  FluidMesh mesh;
  mesh.source = source;
  mesh.dim = gmsh::model::getDimension();
  if (mesh.dim != 2 && mesh.dim != 3)
    throw ConfigError(source + ": mesh of dimension " + std::to_string(mesh.dim) +
                      "; the fluid needs triangles (2D) or tetrahedra (3D)");
  std::vector<std::size_t> nodeTags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(nodeTags, coordinates, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, int> nodeIndex;
  std::vector<int> used; // node position in nodeTags, per vertex
  auto vertexOf = [&](std::size_t tag) {
    const auto found = nodeIndex.find(tag);
    if (found != nodeIndex.end()) return found->second;
    const int index = static_cast<int>(used.size());
    nodeIndex.emplace(tag, index);
    used.push_back(static_cast<int>(tag));
    return index;
  };
  std::unordered_map<std::size_t, std::size_t> tagPosition;
  for (std::size_t i = 0; i < nodeTags.size(); ++i) tagPosition[nodeTags[i]] = i;

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elementTags, elementNodes;
  gmsh::model::mesh::getElements(types, elementTags, elementNodes, mesh.dim, -1);
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (simplexDimension(types[t]) != mesh.dim) {
      std::string name;
      int d, order, n, nPrimary;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(types[t], name, d, order, n, local, nPrimary);
      throw ConfigError(source + ": cells of type '" + name + "' are not supported; mesh the fluid "
                        "with triangles (2D) or tetrahedra (3D) only");
    }
    const std::size_t perElement = elementNodes[t].size() / elementTags[t].size();
    for (std::size_t e = 0; e < elementTags[t].size(); ++e) {
      std::array<int, 4> cell{-1, -1, -1, -1};
      for (int k = 0; k <= mesh.dim; ++k) cell[k] = vertexOf(elementNodes[t][e * perElement + k]);
      mesh.cells.push_back(cell);
    }
  }
  if (mesh.cells.empty())
    throw ConfigError(source + ": no " + std::string(mesh.dim == 2 ? "triangles" : "tetrahedra") +
                      " in the mesh; was it meshed (gmsh -" + std::to_string(mesh.dim) + ")?");

  // Boundary groups: physical groups of dimension dim − 1, facets by their corner nodes.
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, mesh.dim - 1);
  for (const auto& [groupDim, groupTag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(groupDim, groupTag, name);
    if (name.empty()) name = std::to_string(groupTag);
    auto& facets = mesh.boundaries[name];
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(groupDim, groupTag, entities);
    for (int entity : entities) {
      std::vector<int> facetTypes;
      std::vector<std::vector<std::size_t>> facetTags, facetNodes;
      gmsh::model::mesh::getElements(facetTypes, facetTags, facetNodes, groupDim, entity);
      for (std::size_t t = 0; t < facetTypes.size(); ++t) {
        if (simplexDimension(facetTypes[t]) != mesh.dim - 1) continue;
        const std::size_t perFacet = facetNodes[t].size() / facetTags[t].size();
        for (std::size_t e = 0; e < facetTags[t].size(); ++e) {
          std::array<int, 3> facet{-1, -1, -1};
          for (int k = 0; k < mesh.dim; ++k) {
            const auto found = nodeIndex.find(facetNodes[t][e * perFacet + k]);
            if (found == nodeIndex.end())
              throw ConfigError(source + ": boundary group '" + name +
                                "' has a facet whose node belongs to no cell");
            facet[k] = found->second;
          }
          facets.push_back(facet);
        }
      }
    }
  }

  mesh.points.resize(3, static_cast<int>(used.size()));
  for (std::size_t v = 0; v < used.size(); ++v) {
    const std::size_t p = tagPosition.at(static_cast<std::size_t>(used[v]));
    for (int c = 0; c < 3; ++c) mesh.points(c, static_cast<int>(v)) = coordinates[3 * p + c];
  }

  // Orient every cell positively; a degenerate one is an error the user must fix in the mesher.
  for (int c = 0; c < mesh.cellCount(); ++c) {
    auto& cell = mesh.cells[c];
    Eigen::Matrix3d edges = Eigen::Matrix3d::Identity();
    for (int k = 0; k < mesh.dim; ++k)
      edges.col(k) = mesh.points.col(cell[k + 1]) - mesh.points.col(cell[0]);
    const double volume = edges.topLeftCorner(mesh.dim, mesh.dim).determinant();
    double scale = 0.0;
    for (int k = 0; k < mesh.dim; ++k) scale = std::max(scale, edges.col(k).norm());
    if (!(std::abs(volume) > 1e-14 * std::pow(scale, mesh.dim)))
      throw DataError(source + ": cell " + std::to_string(c) + " is degenerate (zero volume); "
                      "remesh the domain");
    if (volume < 0) std::swap(cell[0], cell[1]);
  }
  return mesh;
}

} // namespace

FluidMesh fromGmshModel(const std::string& sourceName) { return convert(sourceName); }

FluidMesh readGmshFile(const std::string& path) {
  // gmsh only logs a missing file and then holds an empty model.
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(path + ": no such mesh file");
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  try {
    gmsh::open(path);
    // A .geo file is geometry only: mesh it here, with its own size settings.
    if (path.size() > 4 && path.substr(path.size() - 4) == ".geo")
      gmsh::model::mesh::generate(gmsh::model::getDimension());
  } catch (...) {
    gmsh::finalize();
    throw ConfigError(path + ": cannot be read as a gmsh mesh; check the path and that it is a "
                      ".msh file (format 4) or a .geo file gmsh can mesh");
  }
  try {
    FluidMesh mesh = convert(path);
    gmsh::finalize();
    return mesh;
  } catch (...) {
    gmsh::finalize();
    throw;
  }
}

} // namespace systole::fluid::ns
