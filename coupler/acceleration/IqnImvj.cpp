#include "IqnImvj.hpp"

#include "common/Error.hpp"

namespace systole::acceleration {

IqnImvj::IqnImvj(QuasiNewtonSettings settings, Preconditioner preconditioner,
                 config::ImvjRestart restart, long chunkWindows)
    : QuasiNewton([&] {
        settings.reuseWindows = 0; // the Jacobian carries the past, not old columns
        return settings;
      }(), std::move(preconditioner)),
      restart_(restart), chunk_(chunkWindows) {
  if (chunk_ < 1) throw ConfigError("chunk-windows must be >= 1");
}

Eigen::VectorXd IqnImvj::applyPast(const Eigen::VectorXd& v) const {
  Eigen::VectorXd out = (1.0 - settings().complementRelaxation) * v;
  for (const auto& f : factors_)
    out += f.wTilde * f.r.triangularView<Eigen::Upper>().solve(f.q.transpose() * f.weights.apply(v));
  return out;
}

Eigen::MatrixXd IqnImvj::correctedW() const {
  const auto& cols = columns();
  Eigen::MatrixXd w(cols.front().w.size(), static_cast<Eigen::Index>(cols.size()));
  Eigen::Index j = 0;
  for (const auto& c : cols) {
    w.col(j) = c.w - applyPast(c.v);
    ++j;
  }
  return w;
}

Eigen::VectorXd IqnImvj::update(const Eigen::VectorXd& output, const Eigen::VectorXd& residual) {
  const Eigen::VectorXd scaled = preconditioner().apply(residual);
  const Eigen::VectorXd alpha = qr().solve(scaled);
  return output - correctedW() * alpha - applyPast(residual);
}

Eigen::VectorXd IqnImvj::fallback(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                                  const Eigen::VectorXd& residual) {
  // First iteration of a window: the Jacobian of past windows alone, once there is one.
  if (factors_.empty()) return QuasiNewton::fallback(input, output, residual);
  return output - applyPast(residual);
}

void IqnImvj::windowConverged() {
  if (!columns().empty()) {
    const Eigen::Index n = columns().front().w.size();
    Eigen::MatrixXd w(n, static_cast<Eigen::Index>(columns().size())), v(w.rows(), w.cols());
    Eigen::Index j = 0;
    for (const auto& c : columns()) {
      w.col(j) = c.w;
      v.col(j++) = c.v;
    }
    Factor f{correctedW(), w, v, qr().q(), qr().r(), preconditioner()};
    factors_.push_front(std::move(f));
  }
  if (static_cast<long>(factors_.size()) > chunk_) {
    if (restart_ == config::ImvjRestart::Zero) factors_.clear();
    else if (restart_ == config::ImvjRestart::LastWindow) {
      // J from the newest window alone: its correction becomes its whole secant information.
      factors_.erase(factors_.begin() + 1, factors_.end());
      factors_.front().wTilde =
          factors_.front().w - (1.0 - settings().complementRelaxation) * factors_.front().v;
    }
  }
  QuasiNewton::windowConverged();
}

} // namespace systole::acceleration
