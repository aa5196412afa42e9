#include "solid-solver/fe/TimeIntegrator.hpp"

#include "common/Error.hpp"

namespace systole::solid {

TimeScheme timeSchemeFromName(const std::string& name) {
  if (name == "static") return TimeScheme::Static;
  if (name == "newmark") return TimeScheme::Newmark;
  if (name == "generalized-alpha") return TimeScheme::GeneralizedAlpha;
  throw ConfigError("unknown time scheme '" + name + "'; use static, newmark or generalized-alpha");
}

LoadStiffness loadStiffnessFromName(const std::string& name, const std::string& linearSolverKind) {
  if (name == "off") return LoadStiffness::Off;
  if (name == "symmetric") return LoadStiffness::Symmetric;
  if (name == "full") return LoadStiffness::Full;
  if (name == "auto") return linearSolverKind == "umfpack" ? LoadStiffness::Full : LoadStiffness::Symmetric;
  throw ConfigError("unknown load-stiffness '" + name + "'; use auto, full, symmetric or off");
}

void TimeIntegrator::addLoadStiffness(const Eigen::VectorXd& u, double loadFactor, fem::SparseMatrix& K) const {
  if (settings_.loadStiffness == LoadStiffness::Off) return;
  if (model_.addLoadStiffness(u, loadFactor, K) && settings_.loadStiffness == LoadStiffness::Symmetric)
    K.symmetrize();
}

TimeIntegrator::TimeIntegrator(SolidModel& model, IntegratorSettings settings)
    : model_(model), settings_(std::move(settings)),
      solver_(fem::makeLinearSolver(settings_.linearSolver)), K_(model.pattern()), M_(model.pattern()) {
  const int n = model_.dofCount();
  state_.u = Eigen::VectorXd::Zero(n); // prescribed values enter at the first solve
  state_.v = Eigen::VectorXd::Zero(n);
  state_.a = Eigen::VectorXd::Zero(n);
}

namespace {
void zeroFixed(const std::vector<char>& fixed, Eigen::VectorXd& r) {
  for (Eigen::Index i = 0; i < r.size(); ++i)
    if (fixed[i]) r[i] = 0;
}
} // namespace

NewtonResult TimeIntegrator::solveStatic(double loadFactor) {
  const auto& fixed = model_.fixed();
  Eigen::VectorXd fint, fext;
  auto evaluate = [&](const Eigen::VectorXd& u, Eigen::VectorXd& R, fem::SparseMatrix* K) {
    model_.internalForce(u, fint, K);
    model_.externalForce(u, loadFactor, fext);
    R = fint - fext;
    zeroFixed(fixed, R);
    if (K) {
      addLoadStiffness(u, loadFactor, *K);
      K->constrain(fixed);
    }
    return std::max(fext.norm(), fint.norm());
  };
  // Prescribed values that changed since the last solve enter through a linear predictor
  // (K Δu = -R - K g on the free dofs, g the jump of the prescribed values), not by moving the
  // boundary nodes alone, which would invert the boundary cells under large prescribed motion.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model_.dofCount());
  for (int i = 0; i < model_.dofCount(); ++i)
    if (fixed[i]) g[i] = model_.prescribed()[i] - state_.u[i];
  if (g.norm() > 0) {
    Eigen::VectorXd R, Kg, du;
    model_.internalForce(state_.u, fint, &K_);
    model_.externalForce(state_.u, loadFactor, fext);
    addLoadStiffness(state_.u, loadFactor, K_);
    K_.multiply(g, Kg);
    model_.sumOverRanks(Kg); // K is this rank's part
    R = -(fint - fext) - Kg;
    zeroFixed(fixed, R);
    K_.constrain(fixed);
    tangentStep_ = 0; // the solver's operator is no dynamic tangent from here on
    solver_->setOperator(K_);
    solver_->solve(R, du);
    zeroFixed(fixed, du);
    state_.u += du + g;
  }
  // Force scale for the residual test: the load, or the internal force including the reactions
  // on fixed dofs (a purely displacement-driven problem has no load).
  Eigen::VectorXd probe;
  model_.externalForce(state_.u, loadFactor, probe);
  zeroFixed(fixed, probe);
  model_.internalForce(state_.u, fint, nullptr);
  // Full Newton: a load increment changes the tangent too much for reuse to pay.
  NewtonSettings newton = settings_.newton;
  newton.tangentReuse = 0;
  bool factored = false;
  tangentStep_ = 0;
  return solveNewton(evaluate, state_.u, K_, *solver_, newton, std::max(probe.norm(), fint.norm()), factored);
}

NewtonResult TimeIntegrator::solveStaticIncrementally(int steps) {
  NewtonResult total;
  Eigen::VectorXd previous = state_.u;
  for (int s = 1; s <= steps; ++s) {
    // Equal load increments: from the second on, start Newton from the linear extrapolation of
    // the last two solutions (saves about one iteration per increment), unless that start
    // turns an element inside out.
    if (s > 1) {
      const Eigen::VectorXd last = state_.u;
      state_.u = 2 * last - previous;
      for (int i = 0; i < model_.dofCount(); ++i)
        if (model_.fixed()[i]) state_.u[i] = last[i];
      try {
        Eigen::VectorXd f;
        model_.internalForce(state_.u, f, nullptr);
      } catch (const DataError&) {
        state_.u = last;
      }
      previous = last;
    }
    const NewtonResult r = solveStatic(static_cast<double>(s) / steps);
    total.iterations += r.iterations;
    total.residual = r.residual;
    total.reference = r.reference;
    total.converged = r.converged;
    total.residuals.insert(total.residuals.end(), r.residuals.begin(), r.residuals.end());
  }
  return total;
}

void TimeIntegrator::initialAcceleration() {
  if (!haveMass_) {
    model_.massMatrix(M_);
    haveMass_ = true;
  }
  Eigen::VectorXd fint, fext;
  model_.internalForce(state_.u, fint, nullptr);
  model_.externalForce(state_.u, 1.0, fext);
  Eigen::VectorXd r = fext - fint;
  zeroFixed(model_.fixed(), r);
  fem::SparseMatrix M = M_;
  M.constrain(model_.fixed());
  tangentStep_ = 0;
  solver_->setOperator(M);
  solver_->solve(r, state_.a);
  state_.accelerationKnown = true;
}

namespace {

struct AlphaCoefficients {
  double am, af, beta, gamma;
};

// Newmark's average acceleration, or generalized-α's from ρ∞ (TimeIntegrator.hpp).
AlphaCoefficients alphaCoefficients(const IntegratorSettings& settings) {
  if (settings.scheme != TimeScheme::GeneralizedAlpha) return {0, 0, 0.25, 0.5};
  const double rho = settings.spectralRadius;
  const double am = (2 * rho - 1) / (rho + 1), af = rho / (rho + 1);
  return {am, af, 0.25 * (1 - am + af) * (1 - am + af), 0.5 - am + af};
}

} // namespace

bool TimeIntegrator::repeatsLastStep(double dt) const {
  return lastStep_ == dt && lastStart_.time == state_.time && lastStart_.u.size() == state_.u.size() &&
         lastStart_.u == state_.u && lastStart_.v == state_.v && lastStart_.a == state_.a;
}

Eigen::VectorXd TimeIntegrator::withPrescribed(const Eigen::VectorXd& from) const {
  Eigen::VectorXd u = from;
  for (int i = 0; i < model_.dofCount(); ++i)
    if (model_.fixed()[i]) u[i] = model_.prescribed()[i];
  return u;
}

NewtonResult TimeIntegrator::step(double dt) {
  if (settings_.scheme == TimeScheme::Static) {
    state_.time += dt;
    return solveStatic(1.0);
  }
  if (!state_.accelerationKnown) initialAcceleration();
  const AlphaCoefficients alpha = alphaCoefficients(settings_);
  const double am = alpha.am, af = alpha.af, beta = alpha.beta, gamma = alpha.gamma;
  const auto& fixed = model_.fixed();
  const SolidState old = state_;
  // a_{n+1}(u) = (u - u_n - dt v_n)/(β dt²) - (1/2 - β)/β a_n
  const double c0 = 1 / (beta * dt * dt);
  Eigen::VectorXd fint, fext, Ma;
  auto accelerationOf = [&](const Eigen::VectorXd& u) {
    return Eigen::VectorXd(c0 * (u - old.u - dt * old.v) - (0.5 - beta) / beta * old.a);
  };
  // The force scale of R: its round-off floor is relative to the inertia, internal and external
  // forces it balances, not to the load alone (a small load on a swinging body).
  auto evaluate = [&](const Eigen::VectorXd& u, Eigen::VectorXd& R, fem::SparseMatrix* K) {
    const Eigen::VectorXd aMid = (1 - am) * accelerationOf(u) + am * old.a;
    const Eigen::VectorXd uMid = (1 - af) * u + af * old.u;
    model_.internalForce(uMid, fint, K);
    model_.externalForce(uMid, 1.0, fext);
    M_.multiply(aMid, Ma);
    model_.sumOverRanks(Ma); // M is this rank's part
    R = Ma + fint - fext;
    zeroFixed(fixed, R);
    if (K) {
      addLoadStiffness(uMid, 1.0, *K);
      // ∂R/∂u = (1-αm) c0 M + (1-αf) K(uMid): K's pattern is M's.
      auto& k = K->values();
      const auto& m = M_.values();
      for (std::size_t i = 0; i < k.size(); ++i) k[i] = (1 - af) * k[i] + (1 - am) * c0 * m[i];
      K->constrain(fixed);
    }
    return std::max({Ma.norm(), fint.norm(), fext.norm()});
  };
  // Predictor: the last displacement. Extrapolating it (u_n + dt v_n) multiplies the velocity of
  // the mesh's stiff modes by dt: generalized-α with ρ∞ < 1 keeps such velocity (γ > 1/2) after
  // a sudden load, and the extrapolated start compressed the flag's surface cells by 17 % where
  // the solution moves them by 1e-6, making the Saint Venant-Kirchhoff tangent indefinite.
  // A repetition of the last step (implicit coupling: same start, same dt, a load changed by
  // the coupling's last correction) starts from that step's solution instead.
  const bool repeat = repeatsLastStep(dt);
  Eigen::VectorXd u = withPrescribed(repeat ? lastSolution_ : old.u);
  Eigen::VectorXd probe;
  model_.externalForce(u, 1.0, probe);
  zeroFixed(fixed, probe);
  // The effective tangent changes little from one step to the next: start from the factored one
  // (it depends on dt through c0: same dt only); Newton refreshes it when it contracts too little.
  bool factored = tangentStep_ == dt;
  tangentStep_ = 0;
  NewtonResult result;
  try {
    result = solveNewton(evaluate, u, K_, *solver_, settings_.newton, probe.norm(), factored);
  } catch (const DataError&) {
    if (!repeat) throw;
    u = withPrescribed(old.u); // the last solution was a bad start for this load: the usual one
    result = solveNewton(evaluate, u, K_, *solver_, settings_.newton, probe.norm(), factored);
  }
  if (factored) tangentStep_ = dt;
  lastStart_ = old;
  lastSolution_ = u;
  lastStep_ = dt;
  state_.a = accelerationOf(u);
  state_.v = old.v + dt * ((1 - gamma) * old.a + gamma * state_.a);
  state_.u = u;
  state_.time = old.time + dt;
  return result;
}

} // namespace systole::solid
