#pragma once
// The machinery both interface quasi-Newton methods share (Degroote et al. 2009; Lindner et al.
// 2015): residual differences V and output differences W, newest first, from this window and,
// where a method reuses them, from past windows; their preconditioned QR factorization with the
// QR1/QR2 filters; under-relaxation while there is no history yet. Derived classes turn the
// history into the next iterate.
#include "Acceleration.hpp"
#include "Preconditioner.hpp"
#include "QrFactorization.hpp"

#include <deque>

namespace systole::acceleration {

struct QuasiNewtonSettings {
  double initialRelaxation = 0.1;
  long columns = 50;
  long reuseWindows = 0;
  config::QrFilter filter = config::QrFilter::Qr2;
  double filterLimit = 1e-3;
  double complementRelaxation = 1.0; ///< see config::AccelerationSettings
};

class QuasiNewton : public Acceleration {
public:
  QuasiNewton(QuasiNewtonSettings settings, Preconditioner preconditioner);
  Eigen::VectorXd next(const Eigen::VectorXd& input, const Eigen::VectorXd& output) final;
  void record(const Eigen::VectorXd& input, const Eigen::VectorXd& output) final;
  void windowConverged() override;
  /// Columns currently in the least-squares system (after filtering).
  Eigen::Index columnCount() const { return static_cast<Eigen::Index>(columns_.size()); }

protected:
  struct Column {
    Eigen::VectorXd v; ///< residual difference r^k - r^{k-1} (unscaled)
    Eigen::VectorXd w; ///< output difference x~^k - x~^{k-1}
    long window;       ///< window it was made in
  };

  /// The next iterate from the history (pre: qr() has at least one column, in columns_ order).
  virtual Eigen::VectorXd update(const Eigen::VectorXd& output, const Eigen::VectorXd& residual) = 0;
  /// The next iterate without history in the least squares (default: relaxation).
  virtual Eigen::VectorXd fallback(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                                   const Eigen::VectorXd& residual);

  const std::deque<Column>& columns() const { return columns_; }
  std::deque<Column>& columns() { return columns_; }
  const QrFactorization& qr() const { return qr_; }
  const Preconditioner& preconditioner() const { return preconditioner_; }
  long window() const { return window_; }
  const QuasiNewtonSettings& settings() const { return settings_; }
  /// Drops columns older than `keepWindows` windows before the current one; QR rebuilt on use.
  void dropOldWindows(long keepWindows);

private:
  /// Takes (input, output) into the history; returns the residual.
  Eigen::VectorXd absorb(const Eigen::VectorXd& input, const Eigen::VectorXd& output);
  void rebuild();
  void applyQr1();

  QuasiNewtonSettings settings_;
  Preconditioner preconditioner_;
  std::deque<Column> columns_;
  QrFactorization qr_;
  bool dirty_ = true; ///< qr_ does not match columns_ (scaled) any more
  bool havePrevious_ = false;
  Eigen::VectorXd previousResidual_, previousOutput_;
  long window_ = 0;
};

} // namespace systole::acceleration
