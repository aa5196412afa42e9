#pragma once
// Implicit time integration of M a + f_int(u) = f_ext(t, u) by the generalized-α method of Chung
// & Hulbert (1993), Newmark's displacement/velocity update with
//   αm = (2ρ∞ - 1)/(ρ∞ + 1),  αf = ρ∞/(ρ∞ + 1),  γ = 1/2 - αm + αf,  β = (1 - αm + αf)²/4,
// balance at the intermediate point: M a_{n+1-αm} + f_int(u_{n+1-αf}) = f_ext(u_{n+1-αf}),
// x_{n+1-α} = (1-α) x_{n+1} + α x_n. Newmark average acceleration is αm = αf = 0, β = 1/4,
// γ = 1/2 (energy conserving for linear problems). Static: M = 0, one load factor per step.
#include "solid-solver/fe/Newton.hpp"
#include "solid-solver/fe/SolidModel.hpp"

#include <memory>

namespace systole::solid {

enum class TimeScheme { Static, Newmark, GeneralizedAlpha };

/// What the Newton tangent holds of the follower-pressure load stiffness: nothing (Newton then
/// converges linearly under follower pressure), its symmetric part (the tangent stays symmetric,
/// for CHOLMOD or CG; exact when the assembled load stiffness is symmetric, see
/// SolidModel::addLoadStiffness), or all of it (needs a solver for non-symmetric matrices:
/// umfpack, or petsc with LU/GMRES).
enum class LoadStiffness { Off, Symmetric, Full };

struct IntegratorSettings {
  TimeScheme scheme = TimeScheme::Static;
  double spectralRadius = 1.0; ///< ρ∞ ∈ [0, 1], generalized-α only
  NewtonSettings newton;
  fem::LinearSolverOptions linearSolver;
  LoadStiffness loadStiffness = LoadStiffness::Symmetric;
};

/// Everything needed to repeat a time step exactly (implicit coupling).
struct SolidState {
  Eigen::VectorXd u, v, a;
  double time = 0;
  /// a is the consistent initial acceleration (or came from a step). Part of the state, so a
  /// checkpoint taken before the first step makes its repetition compute a0 again.
  bool accelerationKnown = false;
};

class TimeIntegrator {
public:
  /// Borrows `model`; it must outlive the integrator.
  TimeIntegrator(SolidModel& model, IntegratorSettings settings);

  /// Static equilibrium at load factor `loadFactor` (1 = full load), from the current u.
  NewtonResult solveStatic(double loadFactor);
  /// Static solve in `steps` equal load increments (for large deformations); from the second
  /// increment on, Newton starts from the linear extrapolation of the last two solutions.
  NewtonResult solveStaticIncrementally(int steps);
  /// One dynamic step of size dt from the current state. Computes a consistent initial
  /// acceleration M a0 = f_ext - f_int on the first call. Newton starts from u_n, or, when the
  /// step repeats the last one (restored to the same state, same dt: implicit coupling), from
  /// the last one's solution (measured on the flag, 4 solves a window: 3.5 -> 2.7 iterations).
  NewtonResult step(double dt);

  const SolidState& state() const { return state_; }
  void restore(const SolidState& state) { state_ = state; }
  SolidModel& model() { return model_; }
  const IntegratorSettings& settings() const { return settings_; }

private:
  void initialAcceleration();
  /// Whether a step of dt from the state repeats the last one (same start, same dt).
  bool repeatsLastStep(double dt) const;
  /// `from` with the prescribed values on the fixed dofs.
  Eigen::VectorXd withPrescribed(const Eigen::VectorXd& from) const;
  /// Adds the load stiffness at u as the settings ask (before constraints are applied).
  void addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const;
  SolidModel& model_;
  IntegratorSettings settings_;
  std::unique_ptr<fem::LinearSolver> solver_;
  fem::SparseMatrix K_, M_;
  bool haveMass_ = false;
  double tangentStep_ = 0; ///< > 0: the solver holds the dynamic tangent of a step of this size
  SolidState state_;
  /// The last dynamic step: the state it started from and the u it reached. Implicit coupling
  /// repeats a window from its checkpoint with a slightly changed load: that u starts Newton.
  SolidState lastStart_;
  Eigen::VectorXd lastSolution_;
  double lastStep_ = 0;
};

TimeScheme timeSchemeFromName(const std::string& name);
/// "off", "symmetric", "full", or "auto": full for umfpack, symmetric for the other solvers.
LoadStiffness loadStiffnessFromName(const std::string& name, const std::string& linearSolverKind);

} // namespace systole::solid
