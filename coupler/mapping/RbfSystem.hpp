#pragma once
// One RBF interpolation problem on a set of points (all of a mesh for rbf-global, one cluster for
// rbf-pum): the interpolant s(x) = sum_j alpha_j phi(|x - x_j|) + sum_k beta_k p_k(x) of values
// f_j at the points solves the symmetric saddle-point system
//     [ A  P ] [alpha]   [f]        A_ij = phi(|x_i - x_j|),  P_jk = p_k(x_j),
//     [ P' 0 ] [beta ] = [0],
// with p = (1, linear terms) for the linear polynomial. The linear terms are the point set's
// principal coordinates, centred and divided by their spread, so P' P = m I exactly: the
// polynomial block is perfectly conditioned. A direction in which the points have no extent
// (a flat patch) is left out, since no data can fix a slope across it.
//
// Ownership: copies the point coordinates. The factorization lives in storage the caller lends
// (one arena for all clusters of a partition-of-unity mapping: one allocation instead of
// thousands) or, without it, in storage of its own. Immutable after construction, so solve() may
// run from several threads.
#include "coupler/mesh/LargeArray.hpp"
#include "coupler/mapping/RadialBasis.hpp"
#include "coupler/mesh/Mesh.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <vector>

namespace systole::mapping {

class RbfSystem {
public:
  /// Factorizes the system on the points `ids` of `mesh` (ids distinct, at least one; with the
  /// polynomial at least 4 points not all on one line is best, fewer only drops terms).
  /// Throws systole::DataError if the matrix is singular to working precision (a shape parameter
  /// or support radius that makes the basis flat or spiky on these points).
  /// `storage`: room for capacity(ids.size()) doubles that outlives this system, or nullptr.
  RbfSystem(const RadialBasis& basis, bool polynomial, const mesh::Mesh& mesh,
            std::vector<std::uint32_t> ids, double* storage = nullptr);
  RbfSystem(const RbfSystem&) = delete;
  RbfSystem& operator=(const RbfSystem&) = delete;

  /// Doubles of storage a system on `points` points needs (the matrix, polynomial included).
  static std::size_t capacity(std::size_t points) { return (points + 4) * (points + 4); }

  /// Unknowns: points + polynomial terms.
  std::size_t size() const { return ids_.size() + axes_.size() + (polynomial_ ? 1 : 0); }
  const std::vector<std::uint32_t>& ids() const { return ids_; }

  /// row[0 .. size()) = weight * (phi(|x - x_j|) for each point j, then p_k(x)): dotted with the
  /// solution of the system, the interpolant at x.
  void evaluationRow(const double* x, double weight, double* row) const;

  /// rhs (size() x columns) is overwritten with M^-1 rhs. M is symmetric, so this also applies
  /// M^-T (the conservative transpose).
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs) const;

private:
  /// Copies the points of `mesh`, finds their centre and principal axes, scales the basis.
  void takePoints(const RadialBasis& basis, const mesh::Mesh& mesh);
  /// Fills the system matrix (n x n, column-major) into `matrix`.
  void assemble(Eigen::Map<Eigen::MatrixXd>& matrix) const;
  /// Factorizes `matrix` in place; throws DataError naming `mesh` when it is singular.
  void factorize(Eigen::Map<Eigen::MatrixXd>& matrix, const mesh::Mesh& mesh);

  RadialBasis basis_;
  bool polynomial_;
  std::vector<std::uint32_t> ids_;
  std::vector<double> points_;         ///< x y z of each point
  Eigen::Vector3d centre_;
  std::vector<Eigen::Vector3d> axes_;  ///< principal directions kept, each divided by its spread
  bool cholesky_ = false;             ///< L L' (positive definite, no polynomial), else P M = L U
  mesh::LargeArray<double> own_;            ///< the factor's storage when none was lent
  const double* factor_ = nullptr;    ///< size() x size(), column-major
  std::vector<int> permutation_;      ///< LU: row i of P M is row permutation_[i] of M
};

} // namespace systole::mapping
