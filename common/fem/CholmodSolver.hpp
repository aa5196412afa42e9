#pragma once
// LinearSolver backed by CHOLMOD's Cholesky LL' (one rank, symmetric positive definite): supernodal
// or simplicial, as CHOLMOD finds faster for the pattern.
#include "common/fem/LinearSolver.hpp"

#include <memory>

namespace systole::fem {

class CholmodSolver : public LinearSolver {
public:
  CholmodSolver();
  ~CholmodSolver() override;
  void setOperator(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  std::string describe() const override { return "cholmod"; }

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace systole::fem
