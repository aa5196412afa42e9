#pragma once
// What the Navier–Stokes solver needs to know, independent of where it came from (a scene file,
// a test). SI units throughout.
#include "fluid-solver/ns/PetscLinearSolver.hpp"
#include "fluid-solver/ns/TimeFunction.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace systole::fluid::ns {

enum class FlowModel { NavierStokes, Stokes };
enum class TimeScheme { Steady, Bdf1, Bdf2 };
/// Newton and Picard iterate each step to the nonlinear tolerance. SemiImplicit solves one linear
/// system per step, convected by the velocity extrapolated from the previous levels (u^n for
/// BDF1, (1 + ω) u^n − ω u^(n−1) for BDF2): no nonlinear iteration, the time order is kept.
enum class Linearization { Newton, Picard, SemiImplicit };
/// TaylorHood: P2–P1, inf-sup stable (the accurate default). StabilizedP1: equal-order P1–P1
/// with SUPG/PSPG/grad-div, ~5× fewer unknowns on the same cells (the fast one; StabilizedP1Kernel.hpp).
enum class FlowElement { TaylorHood, StabilizedP1 };

/// One boundary physical group and its condition.
struct BoundaryCondition {
  enum class Kind {
    Wall,            ///< no-slip: the fluid moves with the (possibly moving) wall
    VelocityInlet,   ///< velocity = profile(x) × time(t) × inward normal
    PressureInlet,   ///< normal traction −p(t) n (pulses), velocity free
    TractionFree,    ///< do-nothing outlet, p = 0
    PressureOutlet,  ///< normal traction −p(t) n
    Resistance,      ///< p = p0 + R Q, Q the outflow of the previous step
    Windkessel,      ///< three-element RCR: p = P_d + R_p Q, C dP_d/dt = Q − (P_d − p0)/R_d
    Symmetry         ///< zero normal velocity on an axis-aligned plane, tangential traction free
  };
  enum class Profile { Uniform, Parabolic };
  std::string group;
  Kind kind = Kind::Wall;
  Profile profile = Profile::Parabolic;
  double peakVelocity = 0.0;     ///< [m/s]: centre-line value (parabolic) or uniform value
  /// Unit flow direction of an inlet; zero (the default): the inward normal of the group.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  TimeFunction time;             ///< factor on the inlet velocity, or the pressure p(t) [Pa]
  double resistance = 0.0;       ///< R or R_p [Pa s/m³]
  double distalResistance = 0.0; ///< R_d [Pa s/m³]
  double compliance = 0.0;       ///< C [m³/Pa]
  double referencePressure = 0.0;///< p0 [Pa]

  bool isNatural() const { return kind != Kind::Wall && kind != Kind::VelocityInlet &&
                                  kind != Kind::Symmetry; }
};

struct NavierStokesSettings {
  FlowModel model = FlowModel::NavierStokes;
  TimeScheme scheme = TimeScheme::Bdf2;
  Linearization linearization = Linearization::Newton;
  FlowElement element = FlowElement::TaylorHood;
  double density = 1.0;   ///< ρ [kg/m³]
  double viscosity = 1.0; ///< dynamic μ [Pa s]
  std::vector<BoundaryCondition> boundaries;
  int maxNonlinearIterations = 25;
  double nonlinearTolerance = 1e-10; ///< max-norm update relative to the max-norm state
  LinearSolverSettings linear;
  /// The flow at t = 0, uniform: both time levels before the first step hold it (the first step
  /// of BDF2 is BDF1 from it; a semi-implicit step convects with it). z must be 0 in 2D.
  Eigen::Vector3d initialVelocity = Eigen::Vector3d::Zero(); ///< [m/s]
  double initialPressure = 0.0;                                ///< [Pa]
};

} // namespace systole::fluid::ns
