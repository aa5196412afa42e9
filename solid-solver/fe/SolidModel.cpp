#include "solid-solver/fe/SolidModel.hpp"

#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/Partition.hpp"
#include "common/fem/Quadrature.hpp"
#include "common/fem/TabulatedShapes.hpp"
#include "solid-solver/fe/ElementKernel.hpp"

#include <algorithm>
#include <cmath>
#include <mpi.h>

#include <sstream>

namespace systole::solid {

using fem::CellBlock;

namespace {

// Facets have at most 9 nodes (Quad9) in at most 3 dimensions: sized on the stack.
using FacetNodal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 3>;
using FacetMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 27, 27>;

const fem::TabulatedShapes& cellShapes(fem::CellType type) {
  return fem::TabulatedShapes::of(type, fem::defaultQuadratureDegree(type));
}

// Surface integrands are one degree above the facet's mass: N_a times a polynomial load.
const fem::TabulatedShapes& facetShapes(fem::CellType type) {
  return fem::TabulatedShapes::of(type, 2 * fem::degreeOf(type) + 1);
}

// Rethrows a material failure with the element that caused it.
[[noreturn]] void failIn(const fem::Mesh& mesh, const CellBlock& block, int c, const Error& e) {
  std::ostringstream message;
  message << mesh.source << ": element " << block.tags[c] << ": " << e.what();
  throw DataError(message.str());
}

// Reference coordinates (and displacements, when `u` is given) of cell c's nodes, row per node.
template <class Nodal>
void gather(const fem::Mesh& mesh, const CellBlock& block, int c, const Eigen::VectorXd* u, Nodal& X,
            Nodal* U) {
  const int dim = static_cast<int>(X.cols());
  const int* nodes = block.cell(c);
  for (int a = 0; a < X.rows(); ++a)
    for (int k = 0; k < dim; ++k) {
      X(a, k) = mesh.coordinates[3 * nodes[a] + k];
      if (U) (*U)(a, k) = (*u)[nodes[a] * dim + k];
    }
}

// The facet's tangents x,ξ (and x,η) at point q: column j = Σ_a x_a dN_a/dξ_j.
Eigen::Matrix<double, 3, 2> tangents(const FacetNodal& x, const Eigen::MatrixXd& dN) {
  Eigen::Matrix<double, 3, 2> T = Eigen::Matrix<double, 3, 2>::Zero();
  for (int a = 0; a < x.rows(); ++a)
    for (int j = 0; j < dN.cols(); ++j)
      for (int k = 0; k < x.cols(); ++k) T(k, j) += x(a, k) * dN(a, j);
  return T;
}

// n da per unit reference measure, by the facet's own orientation (fem::facetNormal's rule).
Eigen::Vector3d areaVector(const Eigen::Matrix<double, 3, 2>& T, int dim) {
  if (dim == 2) return {T(1, 0), -T(0, 0), 0};
  return T.col(0).cross(T.col(1));
}

// Facet c of block b of `load`: its node coordinates (row per node), moved by u when `deformed`.
void facetCoordinates(const fem::Mesh& mesh, const SurfaceLoad& load, std::size_t b, int c,
                      const Eigen::VectorXd& u, bool deformed, FacetNodal& x) {
  const int dim = mesh.dimension;
  const auto& block = load.facets[b];
  const int* nodes = block.cell(c);
  x.resize(block.nodesPerCell(), dim);
  for (int a = 0; a < x.rows(); ++a)
    for (int k = 0; k < dim; ++k)
      x(a, k) = mesh.coordinates[3 * nodes[a] + k] + (deformed ? u[nodes[a] * dim + k] : 0.0);
}

} // namespace

SolidModel::SolidModel(fem::Mesh mesh, Material material)
    : mesh_(std::move(mesh)), material_(material) {
  mesh_.validate();
  pattern_ = fem::SparsityPattern::fromCells(mesh_.nodeCount(), mesh_.cells, dimension());
  fixed_.assign(dofCount(), 0);
  prescribed_ = Eigen::VectorXd::Zero(dofCount());
  gravity_ = Eigen::VectorXd::Zero(dimension());
  // ∫ ρ0 N_a dV, over all cells on every rank (no communication needed for gravity).
  nodalMass_ = Eigen::VectorXd::Zero(mesh_.nodeCount());
  std::size_t cached = 0;
  for (const auto& block : mesh_.cells)
    withCellKernel(block.type, [&]<int Dim, int N>() {
      cached += static_cast<std::size_t>(block.size()) * cellShapes(block.type).size() * ElementKernel<Dim, N>::cachedPerPoint;
    });
  const bool cache = cached * sizeof(double) <= (std::size_t{32} << 20);
  for (const auto& block : mesh_.cells) {
    scatter_.push_back(pattern_->nodeBlockOffsets(block, dimension()));
    withCellKernel(block.type, [&]<int Dim, int N>() {
      using Kernel = ElementKernel<Dim, N>;
      typename Kernel::Nodal X;
      Eigen::Matrix<double, N, 1> nodal;
      const auto& shapes = cellShapes(block.type);
      const std::size_t perCell = static_cast<std::size_t>(shapes.size()) * Kernel::cachedPerPoint;
      auto& gradients = gradients_.emplace_back(cache ? perCell * block.size() : 0);
      for (int c = 0; c < block.size(); ++c) {
        gather(mesh_, block, c, nullptr, X, static_cast<typename Kernel::Nodal*>(nullptr));
        Kernel::mass(material_.density, shapes, X, nullptr, nodal);
        for (int a = 0; a < N; ++a) nodalMass_[block.cell(c)[a]] += nodal[a];
        if (cache) Kernel::cacheGradients(shapes, X, gradients.data() + c * perCell);
      }
    });
  }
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

int SolidModel::addSurfaceLoad(const std::string& group, SurfaceLoadKind kind, bool follower,
                               const std::vector<double>& value) {
  const auto& g = mesh_.group(group, dimension() - 1);
  SurfaceLoad load;
  load.group = group;
  load.kind = kind;
  load.follower = kind != SurfaceLoadKind::Force && follower;
  load.facets = g.blocks;
  load.nodes = g.nodes();
  for (const auto& block : g.blocks) {
    load.signs.push_back(fem::outwardSigns(mesh_, block));
    std::vector<int> entries(block.nodes.size());
    for (std::size_t i = 0; i < entries.size(); ++i)
      entries[i] = static_cast<int>(std::lower_bound(load.nodes.begin(), load.nodes.end(), block.nodes[i]) -
                                    load.nodes.begin());
    load.entries.push_back(std::move(entries));
  }
  const int per = load.valuesPerNode(dimension());
  load.values.resize(load.nodes.size() * per);
  for (std::size_t i = 0; i < load.nodes.size(); ++i)
    for (int k = 0; k < per; ++k) load.values[i * per + k] = value[k];
  loads_.push_back(std::move(load));
  return static_cast<int>(loads_.size()) - 1;
}

SurfacePieces SolidModel::surfacePieces(int index) const {
  const SurfaceLoad& load = loads_[index];
  SurfacePieces pieces;
  std::vector<int> piece;
  for (std::size_t b = 0; b < load.facets.size(); ++b) {
    const auto& block = load.facets[b];
    const auto table = fem::linearPiecesOf(block.type);
    const int n = block.nodesPerCell();
    for (int c = 0; c < block.size(); ++c) {
      const int* entries = load.entries[b].data() + static_cast<std::size_t>(c) * n;
      for (const auto& local : table) {
        piece.clear();
        for (int a : local) piece.push_back(entries[a]);
        // Reversing the order flips the right-hand-rule normal: outward for every piece.
        if (load.signs[b][c] < 0) std::reverse(piece.begin(), piece.end());
        if (piece.size() == 2) pieces.edges.push_back({piece[0], piece[1]});
        else if (piece.size() == 3) pieces.triangles.push_back({piece[0], piece[1], piece[2]});
        else pieces.quads.push_back({piece[0], piece[1], piece[2], piece[3]});
      }
    }
  }
  return pieces;
}

void SolidModel::internalForce(const Eigen::VectorXd& u, Eigen::VectorXd& f,
                               fem::SparseMatrix* K) const {
  f.setZero(dofCount());
  if (K) K->setZero();
  for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
    const auto& block = mesh_.cells[bi];
    withCellKernel(block.type, [&]<int Dim, int N>() {
      using Kernel = ElementKernel<Dim, N>;
      const auto& shapes = cellShapes(block.type);
      typename Kernel::Nodal X, U;
      typename Kernel::Vector fe;
      typename Kernel::Matrix Ke;
      const std::size_t perCell = static_cast<std::size_t>(shapes.size()) * Kernel::cachedPerPoint;
      const double* cache = gradients_[bi].empty() ? nullptr : gradients_[bi].data();
      for (int c = 0; c < block.size(); ++c) {
        if (!mine(bi, c)) continue;
        gather(mesh_, block, c, &u, X, &U);
        try {
          Kernel::internalForce(material_, shapes, X, U, fe, K ? &Ke : nullptr, cache ? cache + c * perCell : nullptr);
        } catch (const Error& e) {
          failIn(mesh_, block, c, e);
        }
        const int* nodes = block.cell(c);
        for (int a = 0; a < N; ++a)
          for (int i = 0; i < Dim; ++i) f[nodes[a] * Dim + i] += fe[a * Dim + i];
        if (K) K->addNodeBlocks(nodes, N, Dim, scatter_[bi].data() + static_cast<std::size_t>(c) * N * N, Ke);
      }
    });
  }
  sumOverRanks(f);
}

double SolidModel::strainEnergy(const Eigen::VectorXd& u) const {
  double sum = 0;
  for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
    const auto& block = mesh_.cells[bi];
    withCellKernel(block.type, [&]<int Dim, int N>() {
      using Kernel = ElementKernel<Dim, N>;
      typename Kernel::Nodal X, U;
      for (int c = 0; c < block.size(); ++c) {
        if (!mine(bi, c)) continue;
        gather(mesh_, block, c, &u, X, &U);
        try {
          sum += Kernel::strainEnergy(material_, cellShapes(block.type), X, U);
        } catch (const Error& e) {
          failIn(mesh_, block, c, e);
        }
      }
    });
  }
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return sum;
}

void SolidModel::massMatrix(fem::SparseMatrix& M) const {
  M.setZero();
  for (std::size_t bi = 0; bi < mesh_.cells.size(); ++bi) {
    const auto& block = mesh_.cells[bi];
    withCellKernel(block.type, [&]<int Dim, int N>() {
      using Kernel = ElementKernel<Dim, N>;
      typename Kernel::Nodal X;
      typename Kernel::Matrix Me;
      Eigen::Matrix<double, N, 1> nodal;
      for (int c = 0; c < block.size(); ++c) {
        if (!mine(bi, c)) continue;
        gather(mesh_, block, c, nullptr, X, static_cast<typename Kernel::Nodal*>(nullptr));
        Kernel::mass(material_.density, cellShapes(block.type), X, &Me, nodal);
        M.addNodeBlocks(block.cell(c), N, Dim, scatter_[bi].data() + static_cast<std::size_t>(c) * N * N, Me);
      }
    });
  }
}

void SolidModel::externalForce(const Eigen::VectorXd& u, double loadFactor, Eigen::VectorXd& f) const {
  const int dim = dimension();
  f.setZero(dofCount());
  // Gravity: ∫ ρ0 N_a g dV.
  for (int a = 0; a < mesh_.nodeCount(); ++a)
    for (int k = 0; k < dim; ++k) f[a * dim + k] = loadFactor * nodalMass_[a] * gravity_[k];
  for (const auto& load : loads_) addSurfaceLoadForce(load, u, loadFactor, f);
}

Eigen::Vector3d SolidModel::loadResultant(int index, const Eigen::VectorXd& u) const {
  const int dim = dimension();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofCount());
  addSurfaceLoadForce(loads_[index], u, 1.0, f);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int node : loads_[index].nodes)
    for (int k = 0; k < dim; ++k) total[k] += f[node * dim + k];
  return total;
}

// Values interpolated from the group's nodes (every rank computes all).
void SolidModel::addSurfaceLoadForce(const SurfaceLoad& load, const Eigen::VectorXd& u, double loadFactor,
                                     Eigen::VectorXd& f) const {
  const int dim = dimension();
  const int per = load.valuesPerNode(dim);
  if (load.kind == SurfaceLoadKind::Force) {
    for (std::size_t i = 0; i < load.nodes.size(); ++i)
      for (int k = 0; k < dim; ++k) f[load.nodes[i] * dim + k] += loadFactor * load.values[i * per + k];
    return;
  }
  FacetNodal x;
  for (std::size_t b = 0; b < load.facets.size(); ++b) {
    const auto& block = load.facets[b];
    const auto& shapes = facetShapes(block.type);
    const int n = block.nodesPerCell();
    for (int c = 0; c < block.size(); ++c) {
      facetCoordinates(mesh_, load, b, c, u, load.follower, x);
      const int* nodes = block.cell(c);
      const int* entries = load.entries[b].data() + static_cast<std::size_t>(c) * n;
      for (int q = 0; q < shapes.size(); ++q) {
        const Eigen::VectorXd& N = shapes.values[q];
        const Eigen::Vector3d area =
            load.signs[b][c] * shapes.rule->weights[q] * areaVector(tangents(x, shapes.gradients[q]), dim);
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        if (load.kind == SurfaceLoadKind::Pressure) {
          double p = 0;
          for (int a = 0; a < n; ++a) p += N[a] * load.values[entries[a]];
          t = -p * area; // -p n da
        } else {
          for (int a = 0; a < n; ++a)
            for (int k = 0; k < dim; ++k) t[k] += N[a] * load.values[entries[a] * per + k];
          t *= area.norm(); // t da (follower) or t dA
        }
        for (int a = 0; a < n; ++a)
          for (int k = 0; k < dim; ++k) f[nodes[a] * dim + k] += loadFactor * N[a] * t[k];
      }
    }
  }
}

bool SolidModel::hasFollowerLoad() const {
  for (const auto& load : loads_)
    if (load.follower) return true;
  return false;
}

bool SolidModel::addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const {
  if (!hasFollowerLoad()) return false;
  if (rank_ != 0) return true; // the ranks' parts are summed: the surface counts once
  const int dim = dimension();
  FacetNodal x;
  FacetMatrix Kf;
  for (const auto& load : loads_) {
    if (!load.follower) continue;
    const bool pressure = load.kind == SurfaceLoadKind::Pressure;
    for (std::size_t b = 0; b < load.facets.size(); ++b) {
      const auto& block = load.facets[b];
      const auto& shapes = facetShapes(block.type);
      const int n = block.nodesPerCell();
      for (int c = 0; c < block.size(); ++c) {
        facetCoordinates(mesh_, load, b, c, u, true, x);
        const int* entries = load.entries[b].data() + static_cast<std::size_t>(c) * n;
        Kf.setZero(n * dim, n * dim);
        for (int q = 0; q < shapes.size(); ++q) {
          const Eigen::VectorXd& N = shapes.values[q];
          const Eigen::MatrixXd& dN = shapes.gradients[q];
          const double w = loadFactor * shapes.rule->weights[q];
          const Eigen::Matrix<double, 3, 2> T = tangents(x, dN); // x,ξ (and x,η)
          if (pressure) {
            double p = 0;
            for (int a = 0; a < n; ++a) p += N[a] * load.values[entries[a]];
            const double scale = w * load.signs[b][c] * p;
            for (int a = 0; a < n; ++a)
              for (int e = 0; e < n; ++e) {
                const double s = scale * N[a];
                auto block3 = Kf.block(a * dim, e * dim, dim, dim);
                if (dim == 2) {
                  // n da = (y,ξ, -x,ξ): ∂/∂x_e = dN_e,ξ [[0, 1], [-1, 0]].
                  block3(0, 1) += s * dN(e, 0);
                  block3(1, 0) -= s * dN(e, 0);
                } else {
                  // ∂(t1 × t2)/∂x_e · v = dN_e,ξ (v × t2) + dN_e,η (t1 × v) = (dN_e,η [t1]× - dN_e,ξ [t2]×) v.
                  const Eigen::Vector3d t = dN(e, 1) * T.col(0) - dN(e, 0) * T.col(1);
                  block3(0, 1) -= s * t[2];
                  block3(0, 2) += s * t[1];
                  block3(1, 0) += s * t[2];
                  block3(1, 2) -= s * t[0];
                  block3(2, 0) -= s * t[1];
                  block3(2, 1) += s * t[0];
                }
              }
            continue;
          }
          // Traction per deformed area: f_a = ∫ N_a t |n da|; ∂|n da|/∂x_e = g_e with, in 2D,
          // g_e = dN_e,ξ x,ξ/|x,ξ|, and in 3D (n̂ the unit normal)
          // g_e = dN_e,ξ (x,η × n̂) + dN_e,η (n̂ × x,ξ).
          Eigen::Vector3d t = Eigen::Vector3d::Zero();
          for (int a = 0; a < n; ++a)
            for (int k = 0; k < dim; ++k) t[k] += N[a] * load.values[entries[a] * dim + k];
          const Eigen::Vector3d normal = areaVector(T, dim).normalized();
          for (int e = 0; e < n; ++e) {
            const Eigen::Vector3d g = dim == 2 ? Eigen::Vector3d(dN(e, 0) * T.col(0).normalized())
                                               : Eigen::Vector3d(dN(e, 0) * T.col(1).cross(normal) +
                                                                 dN(e, 1) * normal.cross(T.col(0)));
            for (int a = 0; a < n; ++a)
              Kf.block(a * dim, e * dim, dim, dim) -= (w * N[a]) * t.head(dim) * g.head(dim).transpose();
          }
        }
        K.addNodeBlocks(block.cell(c), n, dim, nullptr, Kf);
      }
    }
  }
  return true;
}

} // namespace systole::solid
