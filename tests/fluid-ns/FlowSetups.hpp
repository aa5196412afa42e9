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

} // namespace systole::fluid::ns::test
