#include "common/fem/GmshMesh.hpp"

#include "common/Error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <unordered_map>

namespace systole::fem {
namespace {

using NodeIndex = std::unordered_map<std::size_t, int>;

// Appends the elements of entity (dim, tag) to `blocks`, one block per type.
void collectElements(int dim, int tag, const NodeIndex& index, const std::string& source,
                     std::vector<CellBlock>& blocks) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elementTags, nodeTags;
  gmsh::model::mesh::getElements(types, elementTags, nodeTags, dim, tag);
  for (std::size_t t = 0; t < types.size(); ++t) {
    CellType type;
    if (!cellTypeFromGmsh(types[t], type) || dimensionOf(type) != dim) {
      std::ostringstream message;
      message << source << ": element " << elementTags[t].front() << " has gmsh type " << types[t]
              << ", which this solver does not support (use 3/6-node triangles, 4/8/9-node quads, "
                 "4/10-node tetrahedra, 8/20/27-node hexahedra)";
      throw DataError(message.str());
    }
    auto block = std::find_if(blocks.begin(), blocks.end(),
                              [&](const CellBlock& b) { return b.type == type; });
    if (block == blocks.end()) {
      blocks.push_back(CellBlock{type, {}, {}});
      block = blocks.end() - 1;
    }
    block->tags.insert(block->tags.end(), elementTags[t].begin(), elementTags[t].end());
    for (std::size_t node : nodeTags[t]) {
      const auto it = index.find(node);
      if (it == index.end()) {
        std::ostringstream message;
        message << source << ": an element of entity (" << dim << ", " << tag
                << ") uses node " << node << ", which has no coordinates in the file";
        throw DataError(message.str());
      }
      block->nodes.push_back(it->second);
    }
  }
}

// Node coordinates ordered by tag, so that a mesh read twice numbers its nodes the same way;
// returns each tag's index.
NodeIndex readNodes(Mesh& mesh) {
  std::vector<std::size_t> tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(tags, coordinates, parametric, -1, -1, false, false);
  std::vector<int> order(tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return tags[a] < tags[b]; });
  NodeIndex index;
  mesh.nodeTags.resize(order.size());
  mesh.coordinates.resize(3 * order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    mesh.nodeTags[i] = tags[order[i]];
    for (int k = 0; k < 3; ++k) mesh.coordinates[3 * i + k] = coordinates[3 * order[i] + k];
    index[mesh.nodeTags[i]] = static_cast<int>(i);
  }
  return index;
}

// The largest dimension that has elements (0 when none).
int elementDimension() {
  for (int dim = 3; dim >= 1; --dim) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, dim, -1);
    if (!types.empty()) return dim;
  }
  return 0;
}

std::vector<PhysicalGroup> readGroups(const NodeIndex& index, const std::string& source) {
  std::vector<PhysicalGroup> result;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (auto [dim, tag] : groups) {
    PhysicalGroup group;
    group.dimension = dim;
    group.tag = tag;
    gmsh::model::getPhysicalName(dim, tag, group.name);
    if (group.name.empty()) group.name = std::to_string(tag); // unnamed groups go by their number
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) collectElements(dim, entity, index, source, group.blocks);
    result.push_back(std::move(group));
  }
  return result;
}

// Nodes used by no cell of the mesh dimension (e.g. geometry points of an unmeshed curve) would
// make singular systems: drops them and renumbers cells and groups.
void dropUnusedNodes(Mesh& mesh) {
  std::vector<int> newIndex(mesh.nodeCount(), -1);
  for (const auto& block : mesh.cells)
    for (int node : block.nodes) newIndex[node] = 0;
  int count = 0;
  for (int& n : newIndex)
    if (n == 0) n = count++;
  if (count == mesh.nodeCount()) return;
  std::vector<double> x(3 * count);
  std::vector<std::size_t> t(count);
  for (int n = 0; n < mesh.nodeCount(); ++n) {
    if (newIndex[n] < 0) continue;
    t[newIndex[n]] = mesh.nodeTags[n];
    for (int k = 0; k < 3; ++k) x[3 * newIndex[n] + k] = mesh.coordinates[3 * n + k];
  }
  auto renumber = [&](std::vector<CellBlock>& blocks, const std::string& where) {
    for (auto& block : blocks) {
      for (int& node : block.nodes) {
        if (newIndex[node] < 0)
          throw DataError(mesh.source + ": group '" + where + "' uses node " +
                          std::to_string(mesh.nodeTags[node]) + ", which belongs to no " +
                          std::to_string(mesh.dimension) + "D element");
        node = newIndex[node];
      }
    }
  };
  renumber(mesh.cells, "(cells)");
  for (auto& group : mesh.groups) renumber(group.blocks, group.name);
  mesh.coordinates = std::move(x);
  mesh.nodeTags = std::move(t);
}

bool isGeometryFile(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".geo") == 0;
}

} // namespace

Mesh readGmshMesh(const std::string& path) {
  ensureGmsh();
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(path + ": mesh file not found (give a gmsh .msh file, format 4)");
  gmsh::clear();
  runGmsh(path + ": gmsh cannot read it", [&] {
    gmsh::open(path);
    // A .geo file is geometry only: mesh it with its own size settings.
    if (isGeometryFile(path)) gmsh::model::mesh::generate(gmsh::model::getDimension());
  });
  Mesh mesh = meshFromGmshModel(path);
  gmsh::clear();
  return mesh;
}

Mesh generateGmshMesh(const std::string& path, int order, double sizeMax, bool recombine) {
  ensureGmsh();
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(path + ": geometry file not found");
  gmsh::clear();
  runGmsh(path + ": gmsh failed to mesh it", [&] {
    gmsh::open(path);
    if (sizeMax > 0) gmsh::option::setNumber("Mesh.MeshSizeMax", sizeMax);
    gmsh::option::setNumber("Mesh.RecombineAll", recombine ? 1 : 0);
    gmsh::model::mesh::generate(3); // meshes up to the highest dimension present
    gmsh::model::mesh::setOrder(order);
  });
  Mesh mesh = meshFromGmshModel(path);
  gmsh::clear();
  return mesh;
}

Mesh meshFromGmshModel(const std::string& source) {
  ensureGmsh();
  Mesh mesh;
  mesh.source = source;
  const NodeIndex index = readNodes(mesh);
  mesh.dimension = elementDimension();
  if (mesh.dimension < 2)
    throw DataError(source + ": the mesh has no 2D or 3D elements (was it meshed?)");
  collectElements(mesh.dimension, -1, index, source, mesh.cells);
  mesh.groups = readGroups(index, source);
  dropUnusedNodes(mesh);
  return mesh;
}

} // namespace systole::fem
