#pragma once
// Settings shared by the fluid tests.
#include "fluid-solver/ns/NavierStokesSettings.hpp"

namespace systole::fluid::ns::test {

inline BoundaryCondition condition(const std::string& group, BoundaryCondition::Kind kind) {
  BoundaryCondition c;
  c.group = group;
  c.kind = kind;
  return c;
}

inline BoundaryCondition inlet(const std::string& group, double peak,
                               BoundaryCondition::Profile profile) {
  BoundaryCondition c = condition(group, BoundaryCondition::Kind::VelocityInlet);
  c.peakVelocity = peak;
  c.profile = profile;
  return c;
}

/// Flow through test::pipe3d's 1 m pipe at Reynolds ≈ 125 (scaled blood flow): a parabolic
/// inlet ramped up over 0.1 s, no-slip wall, traction-free outlet; BDF2, solved by `kind` to
/// `tolerance` (relative). Taylor–Hood with Newton unless the caller changes the element.
inline NavierStokesSettings pipeFlow(LinearSolverKind kind, double tolerance) {
  NavierStokesSettings settings;
  settings.scheme = TimeScheme::Bdf2;
  settings.density = 1000.0;
  settings.viscosity = 4.0;
  settings.linear.kind = kind;
  settings.linear.relativeTolerance = tolerance;
  BoundaryCondition in = inlet("inlet", 1.0, BoundaryCondition::Profile::Parabolic);
  in.time.kind = TimeFunction::Kind::Ramp;
  in.time.duration = 0.1;
  settings.boundaries = {in, condition("wall", BoundaryCondition::Kind::Wall),
                         condition("outlet", BoundaryCondition::Kind::TractionFree)};
  return settings;
}

} // namespace systole::fluid::ns::test
