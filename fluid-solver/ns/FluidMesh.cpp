#include "fluid-solver/ns/FluidMesh.hpp"

#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/GmshMesh.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace systole::fluid::ns {
namespace {
fem::CellType linearCellType(int dim) { return dim == 2 ? fem::CellType::Tri3 : fem::CellType::Tet4; }
} // namespace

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

double FluidMesh::signedVolume(const Eigen::Matrix3Xd& x, int c) const {
  const auto& reference = fem::ReferenceElement::of(linearCellType(dim));
  Eigen::MatrixXd corners(dim + 1, dim);
  for (int a = 0; a <= dim; ++a) corners.row(a) = x.col(cells[c][a]).head(dim).transpose();
  // The Jacobian of a straight simplex is constant: d! × its volume.
  return fem::jacobianDeterminant(reference, corners, Eigen::Vector3d::Zero()) /
         (dim == 2 ? 2.0 : 6.0);
}

fem::Mesh FluidMesh::linearMesh() const {
  fem::Mesh mesh;
  mesh.source = source;
  mesh.dimension = dim;
  mesh.coordinates.assign(points.data(), points.data() + 3 * vertexCount());
  for (int v = 0; v < vertexCount(); ++v) mesh.nodeTags.push_back(v + 1);
  fem::CellBlock block;
  block.type = linearCellType(dim);
  for (int c = 0; c < cellCount(); ++c) {
    for (int k = 0; k <= dim; ++k) block.nodes.push_back(cells[c][k]);
    block.tags.push_back(static_cast<std::size_t>(c) + 1);
  }
  mesh.cells.push_back(std::move(block));
  return mesh;
}

namespace {

bool isSimplexOf(fem::CellType type, int dim) {
  const fem::Shape shape = fem::shapeOf(type);
  return fem::dimensionOf(type) == dim &&
         (shape == fem::Shape::Line || shape == fem::Shape::Triangle || shape == fem::Shape::Tetrahedron);
}

void requireSimplices(const fem::Mesh& mesh) {
  const std::string& source = mesh.source;
  const int dim = mesh.dimension;
  if (dim != 2 && dim != 3)
    throw ConfigError(source + ": mesh of dimension " + std::to_string(dim) +
                      "; the fluid needs triangles (2D) or tetrahedra (3D)");
  for (const auto& block : mesh.cells)
    if (!isSimplexOf(block.type, dim))
      throw ConfigError(source + ": cells of type '" + fem::nameOf(block.type) + "' are not "
                        "supported; mesh the fluid with triangles (2D) or tetrahedra (3D) only");
  if (mesh.cellCount() == 0)
    throw ConfigError(source + ": no " + std::string(dim == 2 ? "triangles" : "tetrahedra") +
                      " in the mesh; was it meshed (gmsh -" + std::to_string(dim) + ")?");
}

// The cells on their corners; `vertexOf` (per mesh node, −1 for none) numbers the corners in the
// order the cells first use them, `used` lists the mesh node of each vertex.
void takeCells(const fem::Mesh& mesh, FluidMesh& fluid, std::vector<int>& vertexOf,
               std::vector<int>& used) {
  vertexOf.assign(mesh.nodeCount(), -1);
  for (const auto& block : mesh.cells)
    for (int e = 0; e < block.size(); ++e) {
      std::array<int, 4> cell{-1, -1, -1, -1};
      for (int k = 0; k <= fluid.dim; ++k) {
        const int node = block.cell(e)[k];
        if (vertexOf[node] < 0) {
          vertexOf[node] = static_cast<int>(used.size());
          used.push_back(node);
        }
        cell[k] = vertexOf[node];
      }
      fluid.cells.push_back(cell);
    }
  fluid.points.resize(3, static_cast<int>(used.size()));
  for (std::size_t v = 0; v < used.size(); ++v) fluid.points.col(static_cast<int>(v)) = mesh.point(used[v]);
}

// Boundary groups: physical groups of dimension dim − 1, facets by their corner vertices.
void takeBoundaries(const fem::Mesh& mesh, FluidMesh& fluid, const std::vector<int>& vertexOf) {
  for (const auto& group : mesh.groups) {
    if (group.dimension != fluid.dim - 1) continue;
    auto& facets = fluid.boundaries[group.name];
    for (const auto& block : group.blocks) {
      if (!isSimplexOf(block.type, fluid.dim - 1)) continue;
      for (int e = 0; e < block.size(); ++e) {
        std::array<int, 3> facet{-1, -1, -1};
        for (int k = 0; k < fluid.dim; ++k) {
          facet[k] = vertexOf[block.cell(e)[k]];
          if (facet[k] < 0)
            throw ConfigError(mesh.source + ": boundary group '" + group.name +
                              "' has a facet whose node belongs to no cell");
        }
        facets.push_back(facet);
      }
    }
  }
}

// Orients every cell positively; a degenerate one is an error the user must fix in the mesher.
void orientCells(FluidMesh& fluid) {
  for (int c = 0; c < fluid.cellCount(); ++c) {
    auto& cell = fluid.cells[c];
    double scale = 0.0;
    for (int k = 1; k <= fluid.dim; ++k)
      scale = std::max(scale, (fluid.points.col(cell[k]) - fluid.points.col(cell[0])).norm());
    const double volume = fluid.signedVolume(fluid.points, c);
    if (!(std::abs(volume) > 1e-14 * std::pow(scale, fluid.dim) / (fluid.dim == 2 ? 2.0 : 6.0)))
      throw DataError(fluid.source + ": cell " + std::to_string(c) + " is degenerate (zero volume); "
                      "remesh the domain");
    if (volume < 0) std::swap(cell[0], cell[1]);
  }
}

} // namespace

FluidMesh fluidMeshOf(const fem::Mesh& mesh) {
  requireSimplices(mesh);
  FluidMesh fluid;
  fluid.source = mesh.source;
  fluid.dim = mesh.dimension;
  std::vector<int> vertexOf, used;
  takeCells(mesh, fluid, vertexOf, used);
  takeBoundaries(mesh, fluid, vertexOf);
  orientCells(fluid);
  return fluid;
}

FluidMesh fromGmshModel(const std::string& sourceName) {
  return fluidMeshOf(fem::meshFromGmshModel(sourceName));
}

FluidMesh readGmshFile(const std::string& path) {
  fem::restartGmsh();
  return fluidMeshOf(fem::readGmshMesh(path));
}

} // namespace systole::fluid::ns
