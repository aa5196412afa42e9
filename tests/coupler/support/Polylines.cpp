#include "tests/coupler/support/Polylines.hpp"

#include <cmath>
#include <numbers>

namespace systole::test {
namespace {
mesh::Mesh named(const std::string& name) {
  mesh::Mesh m;
  m.name = name;
  m.owner = "Test";
  return m;
}
} // namespace

mesh::Mesh arcEdges(const std::string& name, double radius, double from, double to, int segments) {
  mesh::Mesh m = named(name);
  for (int i = 0; i <= segments; ++i) {
    const double angle = from + (to - from) * i / segments;
    m.coordinates.insert(m.coordinates.end(), {radius * std::cos(angle), radius * std::sin(angle), 0.0});
  }
  for (int i = 0; i < segments; ++i) m.edges.insert(m.edges.end(), {i, i + 1});
  return m;
}

mesh::Mesh circleEdges(const std::string& name, double radius, int segments, double start,
                       bool clockwise, double cx, double cy) {
  mesh::Mesh m = named(name);
  const double step = (clockwise ? -2 : 2) * std::numbers::pi / segments;
  for (int i = 0; i < segments; ++i) {
    const double angle = start + step * i;
    m.coordinates.insert(m.coordinates.end(),
                         {cx + radius * std::cos(angle), cy + radius * std::sin(angle), 0.0});
  }
  for (int i = 0; i < segments; ++i) m.edges.insert(m.edges.end(), {i, (i + 1) % segments});
  return m;
}

mesh::Mesh lineEdges(const std::string& name, double x0, double x1, double y, int segments) {
  mesh::Mesh m = named(name);
  for (int i = 0; i <= segments; ++i)
    m.coordinates.insert(m.coordinates.end(), {x0 + (x1 - x0) * i / segments, y, 0.0});
  for (int i = 0; i < segments; ++i) m.edges.insert(m.edges.end(), {i, i + 1});
  return m;
}

} // namespace systole::test
