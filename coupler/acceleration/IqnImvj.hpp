#pragma once
// Interface quasi-Newton with a multi-vector Jacobian (IQN-IMVJ, Lindner et al. 2015): the
// inverse-Jacobian approximation J of past windows is kept and corrected by this window's
// secant information, x^{k+1} = x~^k - (J r + (W - J V) a),  a = argmin ||V a - r||.
// J is stored as low-rank factors, one per window (W~_j, Q_j, R_j: J v = sum W~_j R_j^-1 Q_j^T v),
// so nothing n×n is formed. Restarts keep the cost bounded: after `chunk` windows, either start
// from scratch (zero) or keep only the newest window's factors (last-window). The factors correct
// a base J_0 = (1 - ω) I, ω the complement-relaxation (1: J_0 = 0, the classic method).
#include "QuasiNewton.hpp"

#include <deque>

namespace systole::acceleration {

class IqnImvj final : public QuasiNewton {
public:
  IqnImvj(QuasiNewtonSettings settings, Preconditioner preconditioner, config::ImvjRestart restart,
          long chunkWindows);
  std::string name() const override { return "iqn-imvj"; }
  void windowConverged() override;
  /// Windows whose factors make up J now.
  std::size_t storedWindows() const { return factors_.size(); }

private:
  Eigen::VectorXd update(const Eigen::VectorXd& output, const Eigen::VectorXd& residual) override;
  Eigen::VectorXd fallback(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                           const Eigen::VectorXd& residual) override;
  /// J v: the base J_0 v plus the stored factors of past windows (v unscaled: each factor applies
  /// the weights it was made with, so later changes of the preconditioner do not distort it).
  Eigen::VectorXd applyPast(const Eigen::VectorXd& v) const;
  /// W - J V for this window's columns.
  Eigen::MatrixXd correctedW() const;

  struct Factor {
    Eigen::MatrixXd wTilde; ///< W - J_before V: this window's correction of J
    Eigen::MatrixXd w, v;   ///< W and V themselves, for a restart that keeps only this window
    Eigen::MatrixXd q, r;   ///< QR of the preconditioned V
    Preconditioner weights; ///< the preconditioner as it was for this window
  };
  std::deque<Factor> factors_; ///< newest first
  config::ImvjRestart restart_;
  long chunk_;
};

} // namespace systole::acceleration
