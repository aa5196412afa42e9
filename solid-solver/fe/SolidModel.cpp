#include "solid-solver/fe/SolidModel.hpp"

#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/Partition.hpp"
#include "common/fem/Quadrature.hpp"
#include "common/fem/ReferenceElement.hpp"

#include <algorithm>
#include <cmath>
#include <mpi.h>

#include <sstream>

namespace systole::solid {

using fem::CellBlock;

SolidModel::SolidModel(fem::Mesh mesh, Material material)
    : mesh_(std::move(mesh)), material_(material) {
  mesh_.validate();
  pattern_ = fem::SparsityPattern::fromCells(mesh_.nodeCount(), mesh_.cells, dimension());
  fixed_.assign(dofCount(), 0);
  prescribed_ = Eigen::VectorXd::Zero(dofCount());
  gravity_ = Eigen::VectorXd::Zero(dimension());
}

void SolidModel::setOwnership(int rank, int size) {
  rank_ = rank;
  size_ = size;
  owner_ = size > 1 ? fem::partitionCells(mesh_, size) : std::vector<std::vector<int>>{};
}

void SolidModel::sumOverRanks(Eigen::VectorXd& v) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void SolidModel::fixDof(int dof, double value) {
  fixed_[dof] = 1;
  prescribed_[dof] = value;
}

void SolidModel::fixGroup(const std::string& group, int component, double value) {
  for (int n : mesh_.group(group, dimension() - 1).nodes()) fixDof(n * dimension() + component, value);
}

void SolidModel::symmetryGroup(const std::string& name) {
  const auto nodes = mesh_.group(name, dimension() - 1).nodes();
  // The axis along which the group is flat (relative to the mesh size of the group).
  double size = 0;
  std::vector<double> spread(dimension());
  for (int k = 0; k < dimension(); ++k) {
    double lo = 1e300, hi = -1e300;
    for (int n : nodes) lo = std::min(lo, mesh_.point(n)[k]), hi = std::max(hi, mesh_.point(n)[k]);
    spread[k] = hi - lo;
    size = std::max(size, spread[k]);
  }
  for (int k = 0; k < dimension(); ++k) {
    if (spread[k] <= 1e-9 * size) {
      for (int n : nodes) fixDof(n * dimension() + k, 0.0);
      return;
    }
  }
  throw ConfigError(mesh_.source + ": symmetry group '" + name +
                    "' is not a plane x, y or z = const; use type: fixed or split the group");
}

int SolidModel::addSurfaceLoad(const std::string& group, bool isPressure, bool follower,
                               const std::vector<double>& value) {
  const auto& g = mesh_.group(group, dimension() - 1);
  SurfaceLoad load;
  load.group = group;
  load.isPressure = isPressure;
  load.follower = isPressure && follower;
  load.facets = g.blocks;
  for (const auto& block : g.blocks) load.signs.push_back(fem::outwardSigns(mesh_, block));
  load.nodes = g.nodes();
  const int per = isPressure ? 1 : dimension();
  load.values.resize(load.nodes.size() * per);
  for (std::size_t i = 0; i < load.nodes.size(); ++i)
    for (int k = 0; k < per; ++k) load.values[i * per + k] = value[k];
  loads_.push_back(std::move(load));
  return static_cast<int>(loads_.size()) - 1;
}

namespace {

// Rethrows a material failure with the element that caused it.
[[noreturn]] void failIn(const fem::Mesh& mesh, const CellBlock& block, int c, const Error& e) {
  std::ostringstream message;
  message << mesh.source << ": element " << block.tags[c] << ": " << e.what();
  throw DataError(message.str());
}

} // namespace

void SolidModel::internalForce(const Eigen::VectorXd& u, Eigen::VectorXd& f,
                               fem::SparseMatrix* K) const {
  const int dim = dimension();
  const int nv = voigtSize(dim);
  const bool linear = material_.geometricallyLinear();
  f.setZero(dofCount());
  if (K) K->setZero();
  Eigen::MatrixXd X, G, Ue, F, S, D, B, Ke, P;
  Eigen::VectorXd N, fe;
  std::vector<int> dofs;
  for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
    const auto& block = mesh_.cells[bi];
    const auto& ref = fem::ReferenceElement::of(block.type);
    const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), fem::defaultQuadratureDegree(block.type));
    const int n = block.nodesPerCell();
    const int ne = n * dim;
    dofs.resize(ne);
    Ue.resize(n, dim);
    B.resize(nv, ne);
    for (int c = 0; c < block.size(); ++c) {
      if (!mine(bi, c)) continue;
      fem::cellCoordinates(mesh_, block, c, X);
      const int* nodes = block.cell(c);
      for (int a = 0; a < n; ++a)
        for (int k = 0; k < dim; ++k) {
          dofs[a * dim + k] = nodes[a] * dim + k;
          Ue(a, k) = u[nodes[a] * dim + k];
        }
      fe.setZero(ne);
      if (K) Ke.setZero(ne, ne);
      for (int q = 0; q < rule.size(); ++q) {
        const double dV = rule.weights[q] * fem::physicalGradients(ref, X, rule.points[q], N, G);
        F = Eigen::MatrixXd::Identity(dim, dim) + Ue.transpose() * G; // F_iJ = δ + u_i,J
        try {
          material_.evaluate(F, S, D);
        } catch (const Error& e) {
          failIn(mesh_, block, c, e);
        }
        // Kinematics: B maps nodal increments to Voigt strain increments δE (δε when linear).
        const Eigen::MatrixXd Fk = linear ? Eigen::MatrixXd::Identity(dim, dim) : F;
        for (int I = 0; I < nv; ++I) {
          const auto [p, r] = voigtPair(dim, I);
          for (int a = 0; a < n; ++a)
            for (int i = 0; i < dim; ++i)
              B(I, a * dim + i) = p == r ? Fk(i, p) * G(a, p) : Fk(i, p) * G(a, r) + Fk(i, r) * G(a, p);
        }
        Eigen::VectorXd Sv(nv);
        for (int I = 0; I < nv; ++I) Sv[I] = S(voigtPair(dim, I).first, voigtPair(dim, I).second);
        fe.noalias() += dV * (B.transpose() * Sv);
        if (!K) continue;
        Ke.noalias() += dV * (B.transpose() * D * B);
        if (!linear) {
          // Geometric stiffness: (∇N_a · S ∇N_b) δ_ik.
          const Eigen::MatrixXd GSG = dV * (G * S * G.transpose());
          for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b)
              for (int i = 0; i < dim; ++i) Ke(a * dim + i, b * dim + i) += GSG(a, b);
        }
      }
      for (int i = 0; i < ne; ++i) f[dofs[i]] += fe[i];
      if (K) K->add(dofs, Ke);
    }
  }
  sumOverRanks(f);
}

void SolidModel::externalForce(const Eigen::VectorXd& u, double loadFactor, Eigen::VectorXd& f) const {
  const int dim = dimension();
  f.setZero(dofCount());
  Eigen::MatrixXd X, G, x;
  Eigen::VectorXd N, area;
  // Gravity: ∫ ρ0 N_a g dV.
  if (gravity_.norm() > 0 && material_.density > 0) {
    for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
      const auto& block = mesh_.cells[bi];
      const auto& ref = fem::ReferenceElement::of(block.type);
      const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), fem::defaultQuadratureDegree(block.type));
      for (int c = 0; c < block.size(); ++c) {
        if (!mine(bi, c)) continue;
        fem::cellCoordinates(mesh_, block, c, X);
        const int* nodes = block.cell(c);
        for (int q = 0; q < rule.size(); ++q) {
          const double dV = rule.weights[q] * fem::physicalGradients(ref, X, rule.points[q], N, G);
          for (int a = 0; a < block.nodesPerCell(); ++a)
            for (int k = 0; k < dim; ++k)
              f[nodes[a] * dim + k] += loadFactor * material_.density * gravity_[k] * N[a] * dV;
        }
      }
    }
  }
  sumOverRanks(f); // the gravity part came from this rank's cells only
  // Surface loads, values interpolated from the group's nodes (every rank computes all of them).
  for (const auto& load : loads_) {
    const int per = load.isPressure ? 1 : dim;
    for (std::size_t b = 0; b < load.facets.size(); ++b) {
      const auto& block = load.facets[b];
      const auto& ref = fem::ReferenceElement::of(block.type);
      const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), 2 * fem::degreeOf(block.type) + 1);
      const int n = block.nodesPerCell();
      std::vector<int> local;
      for (int c = 0; c < block.size(); ++c) {
        loadFacet(load, block, c, u, load.follower, x, local);
        const int* nodes = block.cell(c);
        for (int q = 0; q < rule.size(); ++q) {
          fem::facetNormal(ref, x, rule.points[q], N, area);
          area *= load.signs[b][c] * rule.weights[q];
          Eigen::VectorXd t = Eigen::VectorXd::Zero(dim);
          if (load.isPressure) {
            double p = 0;
            for (int a = 0; a < n; ++a) p += N[a] * load.values[local[a]];
            t = -p * area; // -p n da
          } else {
            for (int a = 0; a < n; ++a)
              for (int k = 0; k < dim; ++k) t[k] += N[a] * load.values[local[a] * per + k];
            t *= area.norm(); // traction per reference area
          }
          for (int a = 0; a < n; ++a)
            for (int k = 0; k < dim; ++k) f[nodes[a] * dim + k] += loadFactor * N[a] * t[k];
        }
      }
    }
  }
}

void SolidModel::loadFacet(const SurfaceLoad& load, const fem::CellBlock& block, int c,
                           const Eigen::VectorXd& u, bool deformed, Eigen::MatrixXd& x,
                           std::vector<int>& entries) const {
  const int dim = dimension(), n = block.nodesPerCell();
  fem::cellCoordinates(mesh_, block, c, x);
  const int* nodes = block.cell(c);
  entries.resize(n);
  for (int a = 0; a < n; ++a) {
    entries[a] = static_cast<int>(std::lower_bound(load.nodes.begin(), load.nodes.end(), nodes[a]) -
                                  load.nodes.begin());
    if (deformed)
      for (int k = 0; k < dim; ++k) x(a, k) += u[nodes[a] * dim + k];
  }
}

bool SolidModel::hasFollowerLoad() const {
  for (const auto& load : loads_)
    if (load.isPressure && load.follower) return true;
  return false;
}

bool SolidModel::addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const {
  if (!hasFollowerLoad()) return false;
  if (rank_ != 0) return true; // the ranks' parts are summed: the surface counts once
  const int dim = dimension();
  Eigen::MatrixXd x, dN, T, Kf;
  Eigen::VectorXd N, nodal;
  std::vector<int> dofs, entries;
  for (const auto& load : loads_) {
    if (!load.isPressure || !load.follower) continue;
    for (std::size_t b = 0; b < load.facets.size(); ++b) {
      const auto& block = load.facets[b];
      const auto& ref = fem::ReferenceElement::of(block.type);
      const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), 2 * fem::degreeOf(block.type) + 1);
      const int n = block.nodesPerCell();
      dofs.resize(n * dim);
      nodal.resize(n);
      for (int c = 0; c < block.size(); ++c) {
        loadFacet(load, block, c, u, true, x, entries);
        const int* nodes = block.cell(c);
        for (int a = 0; a < n; ++a) {
          nodal[a] = load.values[entries[a]];
          for (int k = 0; k < dim; ++k) dofs[a * dim + k] = nodes[a] * dim + k;
        }
        Kf.setZero(n * dim, n * dim);
        for (int q = 0; q < rule.size(); ++q) {
          ref.evaluate(rule.points[q].data(), N, dN);
          const double scale = loadFactor * load.signs[b][c] * rule.weights[q] * N.dot(nodal);
          T = x.transpose() * dN; // tangents x,ξ (and x,η)
          for (int a = 0; a < n; ++a)
            for (int e = 0; e < n; ++e) {
              const double w = scale * N[a];
              auto block3 = Kf.block(a * dim, e * dim, dim, dim);
              if (dim == 2) {
                // n da = (y,ξ, -x,ξ): ∂/∂x_e = dN_e,ξ [[0, 1], [-1, 0]].
                block3(0, 1) += w * dN(e, 0);
                block3(1, 0) -= w * dN(e, 0);
              } else {
                // ∂(t1 × t2)/∂x_e · v = dN_e,ξ (v × t2) + dN_e,η (t1 × v) = (dN_e,η [t1]× - dN_e,ξ [t2]×) v.
                const Eigen::Vector3d t = dN(e, 1) * T.col(0) - dN(e, 0) * T.col(1);
                block3(0, 1) -= w * t[2];
                block3(0, 2) += w * t[1];
                block3(1, 0) += w * t[2];
                block3(1, 2) -= w * t[0];
                block3(2, 0) -= w * t[1];
                block3(2, 1) += w * t[0];
              }
            }
        }
        K.add(dofs, Kf);
      }
    }
  }
  return true;
}

void SolidModel::massMatrix(fem::SparseMatrix& M) const {
  const int dim = dimension();
  M.setZero();
  Eigen::MatrixXd X, G, Me;
  Eigen::VectorXd N;
  std::vector<int> dofs;
  for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
    const auto& block = mesh_.cells[bi];
    const auto& ref = fem::ReferenceElement::of(block.type);
    const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), fem::defaultQuadratureDegree(block.type));
    const int n = block.nodesPerCell();
    dofs.resize(n * dim);
    for (int c = 0; c < block.size(); ++c) {
      if (!mine(bi, c)) continue;
      fem::cellCoordinates(mesh_, block, c, X);
      const int* nodes = block.cell(c);
      Me.setZero(n * dim, n * dim);
      for (int q = 0; q < rule.size(); ++q) {
        const double dV = rule.weights[q] * fem::physicalGradients(ref, X, rule.points[q], N, G);
        const Eigen::MatrixXd NN = material_.density * dV * (N * N.transpose());
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; ++b)
            for (int k = 0; k < dim; ++k) Me(a * dim + k, b * dim + k) += NN(a, b);
      }
      for (int a = 0; a < n; ++a)
        for (int k = 0; k < dim; ++k) dofs[a * dim + k] = nodes[a] * dim + k;
      M.add(dofs, Me);
    }
  }
}

} // namespace systole::solid
