#pragma once
// LinearSolver backed by CHOLMOD's supernodal Cholesky (one rank, symmetric positive definite).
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
