#pragma once
// An assembled SparseMatrix as a PETSc matrix, with the two vectors of its solves, in one of two
// layouts: SequentialMatrix (one rank, PETSC_COMM_SELF: the matrix is this rank's whole system)
// and DistributedMatrix (all ranks of PETSC_COMM_WORLD: each rank's partial matrix, summed; see
// DistributedPetscSolver.hpp). Our vectors hold every unknown on every rank in both.
#include "common/fem/SparseMatrix.hpp"

#include <Eigen/Dense>
#include <petscmat.h>

#include <memory>

namespace systole::fem::petsc {

/// values[index[i]] = from[i] (index empty: values[i] = from[i]) for the local part of `to`.
void copyIn(const Eigen::Ref<const Eigen::VectorXd>& from, Vec to, const std::vector<int>& index = {});
/// to[i] = values[index[i]] (index empty: values[i]) for i < size, of a sequential vector.
void copyOut(Vec from, Eigen::VectorXd& to, int size, const std::vector<int>& index = {});

class CsrMatrix {
public:
  CsrMatrix(); ///< starts PETSc (communicator() needs it)
  virtual ~CsrMatrix();
  /// Hands A's values to PETSc: the first call (and one with another pattern) creates the matrix
  /// and vectors, later ones copy the values in place. Returns that matrix.
  virtual Mat assign(const SparseMatrix& A) = 0;
  /// Our right-hand side (every unknown) into rhs().
  virtual void load(const Eigen::VectorXd& b) = 0;
  /// solution() into our vector (every unknown, on every rank).
  virtual void store(Eigen::VectorXd& x) = 0;
  Vec rhs() const { return rhs_; }
  Vec solution() const { return solution_; }
  virtual MPI_Comm communicator() const = 0;

protected:
  /// True when `A` has another pattern than the matrix (none yet included); keeps A's alive.
  bool newPattern(const SparseMatrix& A);
  virtual void destroy();
  Mat matrix_ = nullptr;
  Vec rhs_ = nullptr, solution_ = nullptr;

private:
  const SparsityPattern* pattern_ = nullptr;
  std::shared_ptr<const SparsityPattern> keepAlive_;
};

class SequentialMatrix : public CsrMatrix {
public:
  ~SequentialMatrix() override;
  Mat assign(const SparseMatrix& A) override;
  void load(const Eigen::VectorXd& b) override { copyIn(b, rhs_); }
  void store(Eigen::VectorXd& x) override;
  MPI_Comm communicator() const override { return PETSC_COMM_SELF; }
};

class DistributedMatrix : public CsrMatrix {
public:
  ~DistributedMatrix() override;
  Mat assign(const SparseMatrix& A) override;
  void load(const Eigen::VectorXd& b) override { copyIn(b.segment(first_, last_ - first_), rhs_); }
  void store(Eigen::VectorXd& x) override;
  MPI_Comm communicator() const override { return PETSC_COMM_WORLD; }

private:
  void create(const SparsityPattern& pattern);
  void destroy() override;
  Vec all_ = nullptr; // the solution gathered on every rank
  VecScatter toAll_ = nullptr;
  PetscInt first_ = 0, last_ = 0; // this rank's rows
};

} // namespace systole::fem::petsc
