#include "fluid-solver/ns/MeshMotion.hpp"

#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace systole::fluid::ns {

struct MeshMotion::Factorization {
  std::vector<int> freeIndex; // vertex → row among free vertices, −1 if prescribed
  std::vector<int> freeVertices;
  Eigen::SparseMatrix<double> coupling; // K_FB: free rows × all vertices (prescribed columns)
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>> cholesky;
  // biharmonic: the whole stiffened Laplacian K (all vertices) and the LU of the mixed system.
  Eigen::SparseMatrix<double> laplacian;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> mixed;
};

MeshMotion::MeshMotion(const FluidMesh& mesh, const MeshMotionSettings& settings)
    : mesh_(mesh), settings_(settings), prescribed_(mesh.vertexCount(), false) {
  for (const auto& [name, facets] : mesh.boundaries)
    for (const auto& facet : facets)
      for (int k = 0; k < mesh.dim; ++k) prescribed_[facet[k]] = true;

  std::vector<std::set<int>> adjacent(mesh.vertexCount());
  for (const auto& cell : mesh.cells)
    for (int a = 0; a <= mesh.dim; ++a)
      for (int b = 0; b <= mesh.dim; ++b)
        if (a != b) adjacent[cell[a]].insert(cell[b]);
  smallestEdge_ = std::numeric_limits<double>::max();
  neighbours_.resize(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
    for (int other : adjacent[v]) {
      const double distance = (mesh.points.col(v) - mesh.points.col(other)).norm();
      smallestEdge_ = std::min(smallestEdge_, distance);
      neighbours_[v].emplace_back(other, 1.0 / distance);
    }

  if (settings_.method == MeshMotionMethod::LaplacianSmoothing) return;
  factorize(Eigen::Matrix3Xd::Zero(3, mesh.vertexCount()));
}

namespace {

// Per cell of the mesh at `points`: its volume and the gradients of its d + 1 shape functions.
struct CellGradients {
  std::vector<double> volumes;
  std::vector<Eigen::MatrixXd> gradients;
  double largest = 0.0; // the largest volume
};

CellGradients cellGradients(const FluidMesh& mesh, const Eigen::Matrix3Xd& points) {
  const int d = mesh.dim;
  const auto& reference = fem::ReferenceElement::of(d == 2 ? fem::CellType::Tri3 : fem::CellType::Tet4);
  CellGradients g;
  g.volumes.resize(mesh.cellCount());
  g.gradients.resize(mesh.cellCount());
  Eigen::MatrixXd X(d + 1, d);
  Eigen::VectorXd N;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    for (int a = 0; a <= d; ++a) X.row(a) = points.col(mesh.cells[c][a]).head(d).transpose();
    // A straight simplex: constant gradients, and det J = d! × its volume.
    const double det = fem::physicalGradients(reference, X, Eigen::Vector3d::Zero(), N, g.gradients[c]);
    g.volumes[c] = det / (d == 2 ? 2.0 : 6.0);
    g.largest = std::max(g.largest, g.volumes[c]);
  }
  return g;
}

// The stiffened Laplacian's entries: harmonic, split into free × free (`inner`) and free ×
// prescribed (`outer`, columns = vertices); biharmonic, whole (`all`) with the lumped mass.
struct LaplacianEntries {
  std::vector<Eigen::Triplet<double>> inner, outer, all;
  std::vector<double> lumped;
};

LaplacianEntries laplacianEntries(const FluidMesh& mesh, const CellGradients& g, double stiffening,
                                  const std::vector<int>& freeIndex, bool biharmonic) {
  const int d = mesh.dim;
  LaplacianEntries e;
  e.lumped.assign(biharmonic ? mesh.vertexCount() : 0, 0.0);
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const auto& cell = mesh.cells[c];
    const double k = std::pow(g.largest / g.volumes[c], stiffening) * g.volumes[c];
    const Eigen::MatrixXd local = k * g.gradients[c] * g.gradients[c].transpose();
    for (int a = 0; a <= d; ++a) {
      if (biharmonic) {
        e.lumped[cell[a]] += g.volumes[c] / (d + 1);
        for (int b = 0; b <= d; ++b) e.all.emplace_back(cell[a], cell[b], local(a, b));
        continue; // the mixed system uses K whole, not split
      }
      const int row = freeIndex[cell[a]];
      if (row < 0) continue;
      for (int b = 0; b <= d; ++b) {
        const int column = freeIndex[cell[b]];
        if (column >= 0) e.inner.emplace_back(row, column, local(a, b));
        else e.outer.emplace_back(row, cell[b], local(a, b));
      }
    }
  }
  return e;
}

// Ciarlet–Raviart: w = −∇·(k∇u) with lumped mass, ∇·(k∇w) = 0 at the free vertices; u given on
// the boundary, and the w-equations of boundary vertices make ∂u/∂n = 0 there. As one symmetric
// system in (w over all vertices, u over the `freeCount` free ones).
Eigen::SparseMatrix<double> mixedSystem(const Eigen::SparseMatrix<double>& laplacian,
                                        const std::vector<double>& lumped,
                                        const std::vector<int>& freeIndex, int freeCount) {
  const int all = static_cast<int>(laplacian.rows());
  std::vector<Eigen::Triplet<double>> mixed;
  for (int v = 0; v < all; ++v) mixed.emplace_back(v, v, lumped[v]);
  for (int column = 0; column < all; ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator it(laplacian, column); it; ++it) {
      const int free = freeIndex[column];
      if (free < 0) continue;
      mixed.emplace_back(static_cast<int>(it.row()), all + free, -it.value()); // −K_{:,F} u_F
      mixed.emplace_back(all + free, static_cast<int>(it.row()), -it.value()); // −K_{F,:} w
    }
  Eigen::SparseMatrix<double> system(all + freeCount, all + freeCount);
  system.setFromTriplets(mixed.begin(), mixed.end());
  return system;
}

} // namespace

void MeshMotion::factorize(const Eigen::Matrix3Xd& base) const {
  // P1 Laplacian with stiffening (V_max / V_e)^χ, split into free and prescribed vertices.
  const FluidMesh& mesh = mesh_;
  factorization_ = std::make_unique<Factorization>();
  base_ = base;
  auto& f = *factorization_;
  f.freeIndex.assign(mesh.vertexCount(), -1);
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (!prescribed_[v]) {
      f.freeIndex[v] = static_cast<int>(f.freeVertices.size());
      f.freeVertices.push_back(v);
    }
  const bool biharmonic = settings_.method == MeshMotionMethod::Biharmonic;
  const auto entries = laplacianEntries(mesh, cellGradients(mesh, mesh.points + base),
                                        settings_.stiffening, f.freeIndex, biharmonic);
  const int n = static_cast<int>(f.freeVertices.size());
  const std::string failed = mesh.source + ": mesh-motion matrix could not be factorized; is the mesh "
                                           "connected and are all boundary facets in physical groups?";
  if (biharmonic) {
    f.laplacian.resize(mesh.vertexCount(), mesh.vertexCount());
    f.laplacian.setFromTriplets(entries.all.begin(), entries.all.end());
    f.mixed.compute(mixedSystem(f.laplacian, entries.lumped, f.freeIndex, n));
    if (f.mixed.info() != Eigen::Success) throw DataError(failed);
    return;
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(entries.inner.begin(), entries.inner.end());
  f.coupling.resize(n, mesh.vertexCount());
  f.coupling.setFromTriplets(entries.outer.begin(), entries.outer.end());
  if (n > 0) {
    f.cholesky.compute(K);
    if (f.cholesky.info() != Eigen::Success) throw DataError(failed);
  }
}

MeshMotion::~MeshMotion() = default;

Eigen::Matrix3Xd MeshMotion::solve(const Eigen::Matrix3Xd& boundary,
                                   const Eigen::Matrix3Xd& previous,
                                   MeshMotionReport* report) const {
  if (settings_.method != MeshMotionMethod::LaplacianSmoothing) {
    if (report) *report = MeshMotionReport{};
    return harmonic(boundary, previous);
  }
  return smooth(boundary, previous, report);
}

Eigen::Matrix3Xd MeshMotion::harmonic(const Eigen::Matrix3Xd& boundary,
                                      const Eigen::Matrix3Xd& previous) const {
  // Incremental: the extension of (boundary - previous) on the mesh at `previous`, plus previous.
  const bool incremental = settings_.incremental && previous.size() == base_.size();
  if (incremental && previous != base_) factorize(previous);
  const Eigen::Matrix3Xd offset = incremental ? base_ : Eigen::Matrix3Xd::Zero(3, mesh_.vertexCount());
  const auto& f = *factorization_;
  Eigen::Matrix3Xd result = offset;
  Eigen::VectorXd prescribedValues = Eigen::VectorXd::Zero(mesh_.vertexCount());
  for (int component = 0; component < mesh_.dim; ++component) {
    for (int v = 0; v < mesh_.vertexCount(); ++v) {
      prescribedValues[v] = prescribed_[v] ? boundary(component, v) - offset(component, v) : 0.0;
      if (prescribed_[v]) result(component, v) = boundary(component, v);
    }
    if (f.freeVertices.empty()) continue;
    Eigen::VectorXd interior;
    if (settings_.method == MeshMotionMethod::Biharmonic) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(mesh_.vertexCount() + f.freeVertices.size());
      rhs.head(mesh_.vertexCount()) = f.laplacian * prescribedValues; // K_{:,B} g to the right
      interior = f.mixed.solve(rhs).tail(f.freeVertices.size());
    } else {
      interior = f.cholesky.solve(-(f.coupling * prescribedValues));
    }
    for (std::size_t i = 0; i < f.freeVertices.size(); ++i)
      result(component, f.freeVertices[i]) += interior[static_cast<int>(i)];
  }
  return result;
}

Eigen::Matrix3Xd MeshMotion::smooth(const Eigen::Matrix3Xd& boundary,
                                    const Eigen::Matrix3Xd& previous,
                                    MeshMotionReport* report) const {
  Eigen::Matrix3Xd current = previous;
  for (int v = 0; v < mesh_.vertexCount(); ++v)
    if (prescribed_[v]) current.col(v) = boundary.col(v);
  const double threshold = settings_.tolerance * smallestEdge_;
  Eigen::Matrix3Xd next = current;
  for (int sweep = 1;; ++sweep) {
    double increment = 0.0;
    for (int v = 0; v < mesh_.vertexCount(); ++v) {
      if (prescribed_[v]) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weights = 0.0;
      for (const auto& [other, weight] : neighbours_[v]) {
        sum += weight * current.col(other);
        weights += weight;
      }
      next.col(v) = sum / weights;
      increment = std::max(increment, (next.col(v) - current.col(v)).norm());
    }
    std::swap(current, next);
    if (increment < threshold || sweep >= settings_.maxSweeps) {
      if (report) *report = {sweep, increment, threshold};
      if (increment >= threshold)
        throw DataError("mesh motion: Laplacian smoothing did not reach its tolerance in " +
                        std::to_string(sweep) + " sweeps (last increment " +
                        std::to_string(increment) + " m); use mesh-motion: harmonic or raise "
                        "max-sweeps");
      return current;
    }
  }
}

} // namespace systole::fluid::ns
