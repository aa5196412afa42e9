#include "coupler/mapping/RbfSystem.hpp"

#include "common/Error.hpp"

#include <Eigen/Eigenvalues>

#include <cassert>
#include <cmath>
#include <sstream>

namespace systole::mapping {
namespace {

// A principal spread below this fraction of the largest is rounding, not extent.
constexpr double kFlat = 1e-9;

} // namespace

RbfSystem::RbfSystem(const RadialBasis& basis, bool polynomial, const mesh::Mesh& mesh,
                     std::vector<std::uint32_t> ids, double* storage)
    : basis_(basis), polynomial_(polynomial), ids_(std::move(ids)) {
  assert(!ids_.empty());
  takePoints(basis, mesh);
  const auto n = static_cast<Eigen::Index>(size());
  if (!storage) {
    own_ = mesh::LargeArray<double>(capacity(ids_.size()));
    storage = own_.data();
  }
  factor_ = storage;
  Eigen::Map<Eigen::MatrixXd> matrix(storage, n, n);
  assemble(matrix);
  factorize(matrix, mesh);
}

void RbfSystem::takePoints(const RadialBasis& basis, const mesh::Mesh& mesh) {
  const std::size_t m = ids_.size();
  points_.resize(3 * m);
  centre_.setZero();
  for (std::size_t j = 0; j < m; ++j) {
    const double* p = mesh.vertex(ids_[j]);
    for (int d = 0; d < 3; ++d) points_[3 * j + d] = p[d];
    centre_ += Eigen::Vector3d(p[0], p[1], p[2]);
  }
  centre_ /= static_cast<double>(m);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double radius2 = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const Eigen::Vector3d x = Eigen::Vector3d(&points_[3 * j]) - centre_;
    covariance += x * x.transpose();
    radius2 = std::max(radius2, x.squaredNorm());
  }
  covariance /= static_cast<double>(m);
  // Scale-free thin-plate spline: work in units of the point set's radius.
  basis_ = basis.scaled(std::sqrt(radius2));
  if (!polynomial_) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const double largest = std::max(eigen.eigenvalues()(2), 0.0);
  for (int k = 2; k >= 0; --k) {
    const double variance = eigen.eigenvalues()(k);
    if (variance > kFlat * kFlat * largest && variance > 0)
      axes_.push_back(eigen.eigenvectors().col(k) / std::sqrt(variance));
  }
}

void RbfSystem::assemble(Eigen::Map<Eigen::MatrixXd>& matrix) const {
  const std::size_t m = ids_.size();
  const auto n = static_cast<Eigen::Index>(size());
  for (std::size_t i = 0; i < m; ++i) {
    const double* xi = &points_[3 * i];
    for (std::size_t j = 0; j <= i; ++j) {
      const double* xj = &points_[3 * j];
      const double r2 = (xi[0] - xj[0]) * (xi[0] - xj[0]) + (xi[1] - xj[1]) * (xi[1] - xj[1]) +
                        (xi[2] - xj[2]) * (xi[2] - xj[2]);
      matrix(i, j) = matrix(j, i) = basis_.ofSquared(r2);
    }
    if (polynomial_) {
      const auto at = static_cast<Eigen::Index>(m);
      matrix(i, at) = matrix(at, i) = 1.0;
      const Eigen::Vector3d x = Eigen::Vector3d(xi) - centre_;
      for (std::size_t k = 0; k < axes_.size(); ++k)
        matrix(i, at + 1 + k) = matrix(at + 1 + k, i) = x.dot(axes_[k]);
    }
  }
  if (polynomial_) matrix.bottomRightCorner(n - m, n - m).setZero();
}

void RbfSystem::factorize(Eigen::Map<Eigen::MatrixXd>& matrix, const mesh::Mesh& mesh) {
  const auto n = static_cast<Eigen::Index>(size());
  // In-place factorizations (Eigen's Ref decompositions overwrite `matrix`); Cholesky when it
  // applies, else LU with partial pivoting (the saddle-point system is indefinite).
  double rcond = 0;
  if (basis_.positiveDefinite() && !polynomial_) {
    const Eigen::MatrixXd copy = matrix; // kept in case Cholesky fails (numerically indefinite)
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(matrix);
    cholesky_ = llt.info() == Eigen::Success;
    if (cholesky_) rcond = llt.rcond();
    else matrix = copy;
  }
  if (!cholesky_) {
    Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(matrix);
    rcond = lu.rcond();
    const auto& p = lu.permutationP().indices();
    // P M = L U with (P x)_{p(i)} = x_i; solve() applies P as a gather.
    permutation_.assign(static_cast<std::size_t>(n), 0);
    for (Eigen::Index i = 0; i < n; ++i) permutation_[static_cast<std::size_t>(p(i))] = static_cast<int>(i);
  }
  if (rcond > 1e-15) return;
  std::ostringstream out;
  out << "the " << basis_.name() << " RBF system on " << ids_.size() << " vertices of mesh "
      << mesh.name << " around (" << centre_.x() << ", " << centre_.y() << ", " << centre_.z()
      << ") is singular to working precision (reciprocal condition number " << rcond
      << "); use a larger shape-parameter or a smaller support-radius (a flatter basis is "
         "worse conditioned), or basis: thin-plate-spline";
  throw DataError(out.str());
}

void RbfSystem::evaluationRow(const double* x, double weight, double* row) const {
  const std::size_t m = ids_.size();
  for (std::size_t j = 0; j < m; ++j) {
    const double* xj = &points_[3 * j];
    const double r2 = (x[0] - xj[0]) * (x[0] - xj[0]) + (x[1] - xj[1]) * (x[1] - xj[1]) +
                      (x[2] - xj[2]) * (x[2] - xj[2]);
    row[j] = weight * basis_.ofSquared(r2);
  }
  if (!polynomial_) return;
  row[m] = weight;
  const Eigen::Vector3d relative = Eigen::Vector3d(x) - centre_;
  for (std::size_t k = 0; k < axes_.size(); ++k) row[m + 1 + k] = weight * relative.dot(axes_[k]);
}

void RbfSystem::solve(Eigen::Ref<Eigen::MatrixXd> rhs) const {
  assert(static_cast<std::size_t>(rhs.rows()) == size());
  const auto n = static_cast<Eigen::Index>(size());
  const Eigen::Map<const Eigen::MatrixXd> factor(factor_, n, n);
  if (cholesky_) {
    factor.triangularView<Eigen::Lower>().solveInPlace(rhs);
    factor.triangularView<Eigen::Lower>().transpose().solveInPlace(rhs);
    return;
  }
  Eigen::MatrixXd permuted(n, rhs.cols());
  for (Eigen::Index i = 0; i < n; ++i) permuted.row(i) = rhs.row(permutation_[static_cast<std::size_t>(i)]);
  factor.triangularView<Eigen::UnitLower>().solveInPlace(permuted);
  factor.triangularView<Eigen::Upper>().solveInPlace(permuted);
  rhs = permuted;
}

} // namespace systole::mapping
