#include "common/fem/Mesh.hpp"

#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/Quadrature.hpp"
#include "common/fem/ReferenceElement.hpp"

#include <algorithm>
#include <sstream>

namespace systole::fem {

int PhysicalGroup::cellCount() const {
  int count = 0;
  for (const auto& block : blocks) count += block.size();
  return count;
}

std::vector<int> PhysicalGroup::nodes() const {
  std::vector<int> result;
  for (const auto& block : blocks) result.insert(result.end(), block.nodes.begin(), block.nodes.end());
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

int Mesh::cellCount() const {
  int count = 0;
  for (const auto& block : cells) count += block.size();
  return count;
}

const PhysicalGroup* Mesh::findGroup(const std::string& name) const {
  for (const auto& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

const PhysicalGroup& Mesh::group(const std::string& name, int dim) const {
  const PhysicalGroup* found = findGroup(name);
  if (found && (dim < 0 || found->dimension == dim)) return *found;
  std::ostringstream message;
  message << source << ": no physical group '" << name << "'";
  if (found) message << " of dimension " << dim << " (it has dimension " << found->dimension << ")";
  message << "; the mesh has:";
  if (groups.empty()) message << " none (add Physical Curve/Surface/Volume to the .geo)";
  for (const auto& g : groups) message << " '" << g.name << "' (dim " << g.dimension << ")";
  throw ConfigError(message.str());
}

void Mesh::validate() const {
  std::vector<char> used(nodeCount(), 0);
  for (const auto& block : cells) {
    const auto& reference = ReferenceElement::of(block.type);
    const auto& rule = quadratureRule(shapeOf(block.type), defaultQuadratureDegree(block.type));
    std::vector<Eigen::Vector3d> probes = rule.points;
    for (int a = 0; a < cornerCountOf(block.type); ++a) probes.push_back(reference.node(a));
    Eigen::MatrixXd X;
    for (int c = 0; c < block.size(); ++c) {
      cellCoordinates(*this, block, c, X);
      for (const auto& xi : probes) {
        const double detJ = jacobianDeterminant(reference, X, xi);
        if (!(detJ > 0)) {
          std::ostringstream message;
          message << source << ": element " << block.tags[c] << " (" << nameOf(block.type)
                  << ") is " << (detJ < 0 ? "inverted" : "degenerate") << " (det J = " << detJ
                  << " at reference point " << xi.head(dimension).transpose()
                  << "); fix the mesh"
                  << (dimension == 2 ? " (plane cells must be counter-clockwise in x-y)" : "");
          throw DataError(message.str());
        }
      }
      for (int a = 0; a < block.nodesPerCell(); ++a) used[block.cell(c)[a]] = 1;
    }
  }
  for (int n = 0; n < nodeCount(); ++n) {
    if (!used[n]) {
      std::ostringstream message;
      message << source << ": node " << nodeTags[n] << " belongs to no " << dimension
              << "D element; remove it or mesh the entity it lies on";
      throw DataError(message.str());
    }
  }
}

} // namespace systole::fem
