#pragma once
// The discrete equations of model `tube-1d`, written once and used by both the partitioned fluid
// (area a given by the solid) and the monolithic reference (a = a(p) by the tube law).
//
// Continuum (density ρ, pressure p in Pa):
//     ∂a/∂t + ∂(a v)/∂x = 0,     ∂(a v)/∂t + ∂(a v²)/∂x + (a/ρ) ∂p/∂x = 0.
//
// Grid: vertices x_i = i Δx, i = 0..N, Δx = L/N, with v_i, p_i, a_i collocated at the vertices
// (the coupling data live there). Interior vertex i = 1..N-1 owns the control volume
// [x_{i-1/2}, x_{i+1/2}]. Time: backward Euler from level n (stored) to n+1 (unknown), step Δt.
//
// Face i+1/2 (between vertices i and i+1), everything at level n+1:
//     mass flux      F = ½(a_i + a_{i+1}) ½(v_i + v_{i+1}) − α (p_{i+1} − p_i)
//     momentum flux  M = F v_up,  v_up = v_i if F >= 0 else v_{i+1}   (first-order upwind)
// The α term is the pressure stabilization of Degroote et al. (2008): with collocated v and p the
// central continuity flux does not see a pressure checkerboard; α (p_{i+1} − 2p_i + p_{i-1}) adds
// the missing coupling, like Rhie–Chow momentum interpolation, with
//     α = a0 / (ρ (v̄ + Δx/Δt)),   v̄ = mean inlet velocity,
// i.e. area over the momentum equation's diagonal per unit volume (the ρ makes it dimensionally a
// flux; the benchmark has ρ = 1). It vanishes for linear p, so it costs no accuracy in uniform
// flow.
//
// Interior vertex i (row 2i continuity, row 2i+1 momentum; both integrated over the cell):
//     continuity  Δx (a_i − a_i^n)/Δt + F_{i+1/2} − F_{i-1/2} = 0
//     momentum    Δx (a_i v_i − a_i^n v_i^n)/Δt + M_{i+1/2} − M_{i-1/2}
//                   + (a_i / 2ρ)(p_{i+1} − p_{i-1}) = 0
// The convecting flux of M is the continuity flux F, so a uniform v is transported exactly.
//
// Inlet, vertex 0 (rows 0, 1):  v_0 = v_in(t^{n+1});  p_0 = 2 p_1 − p_2 (linear extrapolation: the
// pressure is carried to the inlet by the outgoing characteristic v − c < 0).
// Outlet, vertex N (rows 2N, 2N+1):  v_N = 2 v_{N-1} − v_{N-2} (a numerical condition in place of
// the outgoing characteristic v + c > 0), and non-reflection: the incoming Riemann invariant
//     W⁻ = v − ∫_{a0}^{a(p)} c/a da = v − 4 (c(p0) − c(p)),   c(p) = sqrt((2β − p)/(2ρ)),
// (exact for the tube law, common/tube/TubeLaw.hpp; linearized it is p − ρ c v with the
// Moens–Korteweg c when p0 = 0) is held at its initial value W⁻_ref. It is written in p, not a,
// so the outlet condition is the same in both modes.
// With a rigid tube these boundaries reproduce the exact solution (v uniform, p linear) exactly.
//
// Unknowns are interleaved per vertex, u = (v_0, p_0, v_1, p_1, ..., v_N, p_N), so the Jacobian
// is banded (half-bandwidth 4: the boundary rows reach two vertices in).
#include "Tube1dSettings.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <vector>

namespace systole::fluid {

/// One time level of the flow: values at the N+1 vertices.
struct FlowState {
  double time = 0.0;        ///< [s]
  Eigen::VectorXd velocity; ///< v_i [m/s]
  Eigen::VectorXd pressure; ///< p_i [Pa]
  Eigen::VectorXd area;     ///< a_i [m²]
};

/// The rest state of `settings`: v = inlet mean, p = p0, a = a0 at every vertex, t = 0.
FlowState restState(const Tube1dSettings& settings);

using Triplets = std::vector<Eigen::Triplet<double>>;

class TubeFlowEquations {
public:
  /// Pre: settings validated (Tube1dSettings::read). The outlet holds W⁻_ref = the incoming
  /// invariant of `initial`'s outlet values (of which only the last vertex is read).
  TubeFlowEquations(const Tube1dSettings& settings, const FlowState& initial);

  const Tube1dSettings& settings() const { return settings_; }
  const tube::TubeLaw& tubeLaw() const { return law_; }
  int vertexCount() const { return static_cast<int>(settings_.cells) + 1; }
  int unknownCount() const { return 2 * vertexCount(); }
  double spacing() const { return settings_.length / settings_.cells; }
  static int velocityIndex(int vertex) { return 2 * vertex; }
  static int pressureIndex(int vertex) { return 2 * vertex + 1; }

  /// W⁻ = v − 4 (c(p0) − c(p)) for outlet values v, p.
  double incomingInvariant(double velocity, double pressure) const;
  /// α(Δt) above.
  double stabilization(double dt) const;

  /// u = (v_0, p_0, ..., v_N, p_N) of a state, and back (unpack sets velocity and pressure only).
  Eigen::VectorXd pack(const FlowState& state) const;
  void unpack(const Eigen::VectorXd& unknowns, FlowState& state) const;

  /// The residual R(u, a) of the step from `old` to old.time + dt (size unknownCount()), and when
  /// asked its partial derivatives as triplets: dRdu (column = unknown index) and dRda (column =
  /// vertex index of a_i). Pre: u has unknownCount() and area vertexCount() entries, area > 0.
  void evaluate(const FlowState& old, double dt, const Eigen::VectorXd& unknowns,
                const Eigen::VectorXd& area, Eigen::VectorXd& residual, Triplets* dRdu,
                Triplets* dRda) const;

  /// Partitioned system: area given. `jacobian` (optional) = ∂R/∂u.
  void evaluatePartitioned(const FlowState& old, double dt, const Eigen::VectorXd& unknowns,
                           const Eigen::VectorXd& area, Eigen::VectorXd& residual,
                           Eigen::SparseMatrix<double>* jacobian) const;
  /// Monolithic system: a_i = a(p_i) substituted. `jacobian` (optional) = ∂R/∂u + ∂R/∂a · da/dp,
  /// the chain rule applied column by column (a_i depends on p_i only).
  void evaluateMonolithic(const FlowState& old, double dt, const Eigen::VectorXd& unknowns,
                          Eigen::VectorXd& residual, Eigen::SparseMatrix<double>* jacobian) const;
  /// a_i = a(p_i) for the pressures in `unknowns`.
  Eigen::VectorXd lawArea(const Eigen::VectorXd& unknowns) const;

private:
  Tube1dSettings settings_;
  tube::TubeLaw law_;
  double outletInvariant_ = 0.0;
};

} // namespace systole::fluid
