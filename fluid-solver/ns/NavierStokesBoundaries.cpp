// NavierStokesSolver: the boundary conditions — facet normals, the Dirichlet values of walls,
// inlets and symmetry planes at a new time level, the tractions of the natural boundaries.
// Shared by both elements: they only see the velocity nodes of VelocitySpace.
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include "common/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace systole::fluid::ns {
namespace {

constexpr double kFree = std::numeric_limits<double>::quiet_NaN();

} // namespace

Eigen::Vector3d NavierStokesSolver::facetNormal(const std::array<int, 3>& facet,
                                                const Eigen::Matrix3Xd& vertices, int opposite,
                                                double& measure) const {
  Eigen::Vector3d normal;
  if (dim_ == 2) {
    const Eigen::Vector3d t = vertices.col(facet[1]) - vertices.col(facet[0]);
    normal = Eigen::Vector3d(t.y(), -t.x(), 0.0);
    measure = t.norm();
  } else {
    normal = (vertices.col(facet[1]) - vertices.col(facet[0]))
                 .cross(vertices.col(facet[2]) - vertices.col(facet[0]));
    measure = 0.5 * normal.norm();
  }
  normal.normalize();
  if (normal.dot(vertices.col(opposite) - vertices.col(facet[0])) > 0) normal = -normal;
  return normal;
}

void NavierStokesSolver::addBoundaryTractions(const TimeLevel& level,
                                              Eigen::VectorXd& residual) const {
  const int nodes = space_.nodeCount();
  for (std::size_t b = 0; b < settings_.boundaries.size(); ++b) {
    const auto& c = settings_.boundaries[b];
    if (!c.isNatural()) continue;
    double pressure = 0.0;
    switch (c.kind) {
    case BoundaryCondition::Kind::PressureInlet:
    case BoundaryCondition::Kind::PressureOutlet: pressure = c.time(level.time); break;
    case BoundaryCondition::Kind::Resistance:
      pressure = c.referencePressure + c.resistance * state_.outletFlow[b];
      break;
    case BoundaryCondition::Kind::Windkessel:
      pressure = state_.windkessel[b] + c.resistance * state_.outletFlow[b];
      break;
    default: break;
    }
    if (pressure == 0.0) continue;
    const auto& facets = mesh_.boundary(c.group);
    const auto& facetNodes = space_.facetNodes(c.group);
    const auto& opposite = facetOpposite_.at(c.group);
    for (std::size_t f = 0; f < facets.size(); ++f) {
      double measure;
      const Eigen::Vector3d n = facetNormal(facets[f], level.vertices, opposite[f], measure);
      for (int a = 0; a < space_.facetNodeCount(); ++a) {
        const double weight = measure * space_.facetShapeIntegral(a);
        for (int i = 0; i < dim_; ++i) residual[i * nodes + facetNodes[f][a]] += pressure * n[i] * weight;
      }
    }
  }
}

Eigen::Vector3d NavierStokesSolver::groupNormal(const std::string& group) const {
  fluidSideVertices(group); // an unknown group, or one without a condition: the descriptive error
  return groupNormal(group, state_.vertices);
}

Eigen::Vector3d NavierStokesSolver::groupNormal(const std::string& group,
                                                const Eigen::Matrix3Xd& vertices) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto& facets = mesh_.boundary(group);
  const auto& opposite = facetOpposite_.at(group);
  for (std::size_t f = 0; f < facets.size(); ++f) {
    double measure = 0.0;
    const Eigen::Vector3d n = facetNormal(facets[f], vertices, opposite[f], measure);
    sum += n * measure;
  }
  return sum.normalized();
}

const std::vector<int>& NavierStokesSolver::fluidSideVertices(const std::string& group) const {
  mesh_.boundary(group); // an unknown group: the descriptive error naming the mesh's groups
  const auto found = facetOpposite_.find(group);
  if (found == facetOpposite_.end())
    throw ConfigError("fluid: group '" + group + "' has no boundary condition; give it one under "
                      "boundaries:");
  return found->second;
}

Eigen::VectorXd NavierStokesSolver::dirichletValues(const TimeLevel& level) const {
  const int nodes = space_.nodeCount();
  Eigen::VectorXd fixed = Eigen::VectorXd::Constant(unknownCount(), kFree);
  using Kind = BoundaryCondition::Kind;
  // Symmetry first, then inlets, then walls: a node shared with a wall sticks to the wall.
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::Symmetry) continue;
    const Eigen::Vector3d n = groupNormal(c.group, level.vertices);
    int axis;
    if (n.cwiseAbs().maxCoeff(&axis) < 1.0 - 1e-8)
      throw ConfigError("boundary '" + c.group + "': symmetry planes must be normal to x, y or z "
                        "(normal found: " + std::to_string(n.x()) + ", " + std::to_string(n.y()) +
                        ", " + std::to_string(n.z()) + ")");
    for (int node : space_.groupNodes(c.group))
      fixed[axis * nodes + node] = level.meshVelocity(axis, node);
  }
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::VelocityInlet) continue;
    const Eigen::Vector3d n = groupNormal(c.group, level.vertices);
    const std::vector<int> groupNodes = space_.groupNodes(c.group);
    const double scale = c.peakVelocity * c.time(level.time);
    const std::vector<double> profile = inletProfile(c, n, groupNodes, level);
    for (std::size_t k = 0; k < groupNodes.size(); ++k)
      for (int i = 0; i < dim_; ++i)
        fixed[i * nodes + groupNodes[k]] =
            (c.direction.isZero() ? -n[i] : c.direction[i]) * scale * profile[k];
  }
  for (const auto& c : settings_.boundaries) {
    if (c.kind != Kind::Wall) continue;
    for (int node : space_.groupNodes(c.group))
      for (int i = 0; i < dim_; ++i) fixed[i * nodes + node] = level.meshVelocity(i, node);
  }
  // Without a natural boundary the pressure is fixed only up to a constant: pin one vertex.
  if (pinPressure_) fixed[dim_ * nodes] = 0.0;
  return fixed;
}

std::vector<double> NavierStokesSolver::inletProfile(const BoundaryCondition& inlet,
                                                     const Eigen::Vector3d& n,
                                                     const std::vector<int>& groupNodes,
                                                     const TimeLevel& level) const {
  std::vector<double> profile(groupNodes.size(), 1.0);
  if (inlet.profile != BoundaryCondition::Profile::Parabolic) return profile;
  if (dim_ == 2) { // 4 s (w − s) / w² across the inlet's width w
    const Eigen::Vector3d t(-n.y(), n.x(), 0.0);
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (int node : groupNodes) {
      lo = std::min(lo, t.dot(level.nodes.col(node)));
      hi = std::max(hi, t.dot(level.nodes.col(node)));
    }
    const double width = hi - lo;
    for (std::size_t k = 0; k < groupNodes.size(); ++k) {
      const double s = t.dot(level.nodes.col(groupNodes[k])) - lo;
      profile[k] = 4.0 * s * (width - s) / (width * width);
    }
    return profile;
  }
  // 3D: 1 − (r / R)² about the area centre of the inlet's facets.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (const auto& facet : mesh_.boundary(inlet.group)) {
    const Eigen::Vector3d a = level.vertices.col(facet[0]), b = level.vertices.col(facet[1]),
                          d = level.vertices.col(facet[2]);
    const double facetArea = 0.5 * (b - a).cross(d - a).norm();
    centre += facetArea * (a + b + d) / 3.0;
    area += facetArea;
  }
  centre /= area;
  double radius = 0.0;
  auto radial = [&](int node) {
    const Eigen::Vector3d r = level.nodes.col(node) - centre;
    return (r - r.dot(n) * n).norm();
  };
  for (int node : groupNodes) radius = std::max(radius, radial(node));
  for (std::size_t k = 0; k < groupNodes.size(); ++k)
    profile[k] = std::max(0.0, 1.0 - std::pow(radial(groupNodes[k]) / radius, 2));
  return profile;
}

} // namespace systole::fluid::ns
