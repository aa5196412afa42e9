#pragma once
// Interface quasi-Newton with an approximation of the inverse Jacobian from a least-squares
// model (IQN-ILS, Degroote et al. 2009): with V the residual differences and W the output
// differences, x^{k+1} = x~^k + W a,  a = argmin ||V a + r^k||  (in preconditioned norms).
// Columns of the last `reuse-windows` windows stay in V and W. With complement-relaxation ω < 1
// the residual part the columns do not explain, r + V a, gets a relaxed step instead of a full
// one: x^{k+1} = x~^k + W a - (1 - ω)(r^k + V a).
#include "QuasiNewton.hpp"

namespace systole::acceleration {

class IqnIls final : public QuasiNewton {
public:
  using QuasiNewton::QuasiNewton;
  std::string name() const override { return "iqn-ils"; }

private:
  Eigen::VectorXd update(const Eigen::VectorXd& output, const Eigen::VectorXd& residual) override;
};

} // namespace systole::acceleration
