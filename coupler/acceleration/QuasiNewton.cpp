#include "QuasiNewton.hpp"

#include "common/Error.hpp"

namespace systole::acceleration {

using config::QrFilter;

QuasiNewton::QuasiNewton(QuasiNewtonSettings settings, Preconditioner preconditioner)
    : settings_(settings), preconditioner_(std::move(preconditioner)) {
  if (!(settings_.initialRelaxation > 0.0 && settings_.initialRelaxation <= 1.0))
    throw ConfigError("initial-relaxation must be in (0, 1]");
  if (settings_.columns < 1) throw ConfigError("columns must be >= 1");
  if (!(settings_.complementRelaxation > 0.0 && settings_.complementRelaxation <= 1.0))
    throw ConfigError("complement-relaxation must be in (0, 1]");
}

Eigen::VectorXd QuasiNewton::absorb(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  requireSameSize(input, output);
  const Eigen::VectorXd residual = output - input;
  const bool newWindow = !havePrevious_;
  if (preconditioner_.update(residual, output, newWindow)) dirty_ = true;
  if (!newWindow) {
    Column c{residual - previousResidual_, output - previousOutput_, window_};
    columns_.push_front(std::move(c));
    while (static_cast<long>(columns_.size()) > settings_.columns) {
      columns_.pop_back();
      dirty_ = true;
    }
    if (!dirty_ && settings_.filter != QrFilter::Qr2) {
      if (!qr_.insertFront(preconditioner_.apply(columns_.front().v))) columns_.pop_front();
    } else {
      dirty_ = true;
    }
  }
  previousResidual_ = residual;
  previousOutput_ = output;
  havePrevious_ = true;
  if (dirty_) rebuild();
  if (settings_.filter == QrFilter::Qr1) applyQr1();
  return residual;
}

Eigen::VectorXd QuasiNewton::next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  const Eigen::VectorXd residual = absorb(input, output);
  if (columns_.empty()) return fallback(input, output, residual);
  return update(output, residual);
}

void QuasiNewton::record(const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  absorb(input, output);
}

Eigen::VectorXd QuasiNewton::fallback(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                                      const Eigen::VectorXd&) {
  const double w = settings_.initialRelaxation;
  return w * output + (1.0 - w) * input;
}

void QuasiNewton::rebuild() {
  qr_.clear();
  // Newest first: when columns depend on each other, the older one is the one dropped.
  const double minRatio = settings_.filter == QrFilter::Qr2 ? settings_.filterLimit : 0.0;
  for (auto it = columns_.begin(); it != columns_.end();) {
    if (qr_.append(preconditioner_.apply(it->v), minRatio)) ++it;
    else it = columns_.erase(it);
  }
  dirty_ = false;
}

void QuasiNewton::applyQr1() {
  for (Eigen::Index j : qr_.weakColumns(settings_.filterLimit)) {
    qr_.remove(j);
    columns_.erase(columns_.begin() + j);
  }
}

void QuasiNewton::dropOldWindows(long keepWindows) {
  const auto before = columns_.size();
  while (!columns_.empty() && columns_.back().window < window_ - keepWindows) columns_.pop_back();
  if (columns_.size() != before) dirty_ = true;
}

void QuasiNewton::windowConverged() {
  havePrevious_ = false;
  ++window_;
  // Residual differences never span two windows; columns of past windows stay if reused.
  dropOldWindows(settings_.reuseWindows);
}

} // namespace systole::acceleration
