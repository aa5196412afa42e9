#include "IqnIls.hpp"

namespace systole::acceleration {

Eigen::VectorXd IqnIls::update(const Eigen::VectorXd& output, const Eigen::VectorXd& residual) {
  const Eigen::VectorXd alpha = qr().solve(-preconditioner().apply(residual));
  Eigen::VectorXd next = output;
  Eigen::VectorXd unexplained = residual; // r + V alpha: what the columns do not span
  Eigen::Index j = 0;
  for (const auto& c : columns()) {
    next += alpha[j] * c.w;
    unexplained += alpha[j++] * c.v;
  }
  // x^{k+1} = x^k + dX alpha + omega (r + V alpha); omega = 1 is x~^k + W alpha.
  const double omega = settings().complementRelaxation;
  if (omega != 1.0) next -= (1.0 - omega) * unexplained;
  return next;
}

} // namespace systole::acceleration
