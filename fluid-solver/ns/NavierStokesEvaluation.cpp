// NavierStokesSolver: what is read off a solution — wall forces and moments from the discrete
// momentum residual, flow rates through boundary groups, velocity and pressure at a point.
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include "common/Error.hpp"

#include <set>

namespace systole::fluid::ns {

static std::vector<int> unionOfNodes(const VelocitySpace& space, const std::vector<std::string>& groups) {
  std::set<int> nodes;
  for (const auto& group : groups)
    for (int node : space.groupNodes(group)) nodes.insert(node);
  return {nodes.begin(), nodes.end()};
}

Eigen::Vector3d NavierStokesSolver::force(const std::vector<std::string>& groups) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (lastResidual_.size() == 0) return total;
  const int nodes = space_.nodeCount();
  for (int node : unionOfNodes(space_, groups))
    for (int i = 0; i < dim_; ++i) total[i] -= lastResidual_[i * nodes + node];
  return total;
}

Eigen::Matrix3Xd NavierStokesSolver::nodalForces() const {
  const int nodes = space_.nodeCount();
  Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, nodes);
  if (lastResidual_.size() == 0) return forces;
  for (int i = 0; i < dim_; ++i) forces.row(i) = -lastResidual_.segment(i * nodes, nodes).transpose();
  return forces;
}

Eigen::Vector3d NavierStokesSolver::moment(const std::vector<std::string>& groups,
                                           const Eigen::Vector3d& centre) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  if (lastResidual_.size() == 0) return total;
  const int nodes = space_.nodeCount();
  const Eigen::Matrix3Xd positions = space_.nodePositions(state_.vertices);
  for (int node : unionOfNodes(space_, groups)) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int i = 0; i < dim_; ++i) f[i] = -lastResidual_[i * nodes + node];
    total += (positions.col(node) - centre).cross(f);
  }
  return total;
}

double NavierStokesSolver::flowRate(const std::string& group) const {
  return flowRate(group, state_.vertices, state_.velocity);
}

double NavierStokesSolver::flowRate(const std::string& group, const Eigen::Matrix3Xd& vertices,
                                    const Eigen::Matrix3Xd& velocity) const {
  const auto& facets = mesh_.boundary(group);
  const auto& facetNodes = space_.facetNodes(group);
  const auto& opposite = fluidSideVertices(group);
  double total = 0.0;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    double measure;
    const Eigen::Vector3d n = facetNormal(facets[f], vertices, opposite[f], measure);
    for (int a = 0; a < space_.facetNodeCount(); ++a)
      total += measure * space_.facetShapeIntegral(a) * n.dot(velocity.col(facetNodes[f][a]));
  }
  return total;
}

bool NavierStokesSolver::locate(const Eigen::Vector3d& point, int& found,
                                Eigen::Vector4d& lambda) const {
  for (int c = 0; c < mesh_.cellCount(); ++c) {
    const auto& cell = mesh_.cells[c];
    Eigen::Matrix3d edges = Eigen::Matrix3d::Identity();
    for (int k = 0; k < dim_; ++k)
      edges.col(k) = state_.vertices.col(cell[k + 1]) - state_.vertices.col(cell[0]);
    const Eigen::Vector3d local = edges.inverse() * (point - state_.vertices.col(cell[0]));
    lambda.setZero();
    lambda[0] = 1.0;
    for (int k = 0; k < dim_; ++k) {
      lambda[k + 1] = local[k];
      lambda[0] -= local[k];
    }
    if (lambda.head(dim_ + 1).minCoeff() >= -1e-10) {
      found = c;
      return true;
    }
  }
  return false;
}

std::optional<Eigen::Vector3d> NavierStokesSolver::velocityAt(const Eigen::Vector3d& point) const {
  int cell;
  Eigen::Vector4d lambda;
  if (!locate(point, cell, lambda)) return std::nullopt;
  Eigen::VectorXd values;
  space_.shapeValues(lambda.head(dim_ + 1), values);
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (int a = 0; a < space_.cellNodeCount(); ++a)
    u += values[a] * state_.velocity.col(space_.cellNodes()[cell][a]);
  return u;
}

std::optional<double> NavierStokesSolver::pressureAt(const Eigen::Vector3d& point) const {
  int cell;
  Eigen::Vector4d lambda;
  if (!locate(point, cell, lambda)) return std::nullopt;
  double p = 0.0;
  for (int b = 0; b <= dim_; ++b) p += lambda[b] * state_.pressure[mesh_.cells[cell][b]];
  return p;
}

} // namespace systole::fluid::ns
