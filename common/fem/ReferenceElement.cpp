#include "common/fem/ReferenceElement.hpp"

#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace systole::fem {
namespace {

// A value with its gradient in the (up to three) reference coordinates: writing each shape function
// once as a polynomial of Duals gives values and exact derivatives from the same expression.
struct Dual {
  double v = 0;
  std::array<double, 3> d{0, 0, 0};
};
Dual constant(double c) { return {c, {0, 0, 0}}; }
Dual variable(double value, int k) {
  Dual x{value, {0, 0, 0}};
  x.d[k] = 1;
  return x;
}
Dual operator+(Dual a, const Dual& b) {
  a.v += b.v;
  for (int k = 0; k < 3; ++k) a.d[k] += b.d[k];
  return a;
}
Dual operator-(Dual a, const Dual& b) {
  a.v -= b.v;
  for (int k = 0; k < 3; ++k) a.d[k] -= b.d[k];
  return a;
}
Dual operator*(const Dual& a, const Dual& b) {
  Dual r{a.v * b.v, {0, 0, 0}};
  for (int k = 0; k < 3; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
Dual operator*(double s, Dual a) {
  a.v *= s;
  for (auto& g : a.d) g *= s;
  return a;
}
Dual operator+(double s, Dual a) {
  a.v += s;
  return a;
}

using Corners = std::vector<Eigen::Vector3d>;
using Edges = std::vector<std::pair<int, int>>;

// gmsh's corner coordinates and edge order for each shape.
const Corners quadCorners{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
const Edges quadEdges{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
const Corners hexCorners{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const Edges hexEdges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 5}, {2, 3},
                     {2, 6}, {3, 7}, {4, 5}, {4, 7}, {5, 6}, {6, 7}};
const Corners hexFaceCentres{{0, 0, -1}, {0, -1, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const Corners triCorners{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
const Edges triEdges{{0, 1}, {1, 2}, {2, 0}};
const Corners tetCorners{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const Edges tetEdges{{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};

Corners withEdges(Corners nodes, const Edges& edges) {
  const Corners corners = nodes;
  for (auto [a, b] : edges) nodes.push_back(0.5 * (corners[a] + corners[b]));
  return nodes;
}

Corners referenceNodes(CellType type) {
  using enum CellType;
  switch (type) {
  case Point1: return {{0, 0, 0}};
  case Line2: return {{-1, 0, 0}, {1, 0, 0}};
  case Line3: return {{-1, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  case Tri3: return triCorners;
  case Tri6: return withEdges(triCorners, triEdges);
  case Quad4: return quadCorners;
  case Quad8: return withEdges(quadCorners, quadEdges);
  case Quad9: {
    auto nodes = withEdges(quadCorners, quadEdges);
    nodes.push_back({0, 0, 0});
    return nodes;
  }
  case Tet4: return tetCorners;
  case Tet10: return withEdges(tetCorners, tetEdges);
  case Hex8: return hexCorners;
  case Hex20: return withEdges(hexCorners, hexEdges);
  case Hex27: {
    auto nodes = withEdges(hexCorners, hexEdges);
    nodes.insert(nodes.end(), hexFaceCentres.begin(), hexFaceCentres.end());
    nodes.push_back({0, 0, 0});
    return nodes;
  }
  }
  return {};
}

// 1D Lagrange polynomial of the given degree that is 1 at node coordinate a ∈ {-1, 0, 1}.
Dual lagrange1d(const Dual& x, double a, int degree) {
  if (degree == 1) return 0.5 * (1.0 + a * x);
  if (a < -0.5) return 0.5 * (x * (x + constant(-1.0)));
  if (a > 0.5) return 0.5 * (x * (x + constant(1.0)));
  return 1.0 + (-1.0) * (x * x);
}

} // namespace

const ReferenceElement& ReferenceElement::of(CellType type) {
  static std::mutex mutex;
  static std::map<CellType, ReferenceElement> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(type);
  if (it == cache.end()) it = cache.emplace(type, ReferenceElement(type)).first;
  return it->second;
}

ReferenceElement::ReferenceElement(CellType type)
    : type_(type), dim_(dimensionOf(type)), nodes_(referenceNodes(type)) {}

void ReferenceElement::evaluate(const double* xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN) const {
  const int n = nodeCount();
  N.resize(n);
  dN.resize(n, dim_);
  std::array<Dual, 3> x{};
  for (int k = 0; k < dim_; ++k) x[k] = variable(xi[k], k);
  const int degree = degreeOf(type_);
  const Shape shape = shapeOf(type_);

  auto store = [&](int a, const Dual& value) {
    N[a] = value.v;
    for (int k = 0; k < dim_; ++k) dN(a, k) = value.d[k];
  };

  if (shape == Shape::Point) {
    store(0, constant(1.0));
  } else if (shape == Shape::Triangle || shape == Shape::Tetrahedron) {
    // Barycentric coordinates: L_0 = 1 - Σξ, L_k = ξ_k.
    std::array<Dual, 4> L{};
    L[0] = constant(1.0);
    for (int k = 0; k < dim_; ++k) {
      L[k + 1] = x[k];
      L[0] = L[0] - x[k];
    }
    const int corners = dim_ + 1;
    const Edges& edges = shape == Shape::Triangle ? triEdges : tetEdges;
    for (int a = 0; a < corners; ++a)
      store(a, degree == 1 ? L[a] : L[a] * (2.0 * L[a] + constant(-1.0)));
    if (degree == 2) {
      for (int e = 0; e < static_cast<int>(edges.size()); ++e)
        store(corners + e, 4.0 * (L[edges[e].first] * L[edges[e].second]));
    }
  } else if (type_ == CellType::Quad8 || type_ == CellType::Hex20) {
    // Serendipity: corners (Π(1+ξ_k a_k)/2^d)(Σ ξ_k a_k - (d-1)); mid-edge nodes have one zero
    // coordinate k0: (1-ξ_k0²) Π_{k≠k0}(1+ξ_k a_k) / 2^(d-1).
    for (int a = 0; a < n; ++a) {
      const auto& p = nodes_[a];
      int zero = -1;
      for (int k = 0; k < dim_; ++k)
        if (std::abs(p[k]) < 0.5) zero = k;
      Dual value = constant(1.0);
      if (zero < 0) {
        Dual sum = constant(1.0 - dim_);
        for (int k = 0; k < dim_; ++k) {
          value = value * (0.5 * (1.0 + p[k] * x[k]));
          sum = sum + p[k] * x[k];
        }
        value = value * sum;
      } else {
        for (int k = 0; k < dim_; ++k)
          value = value * (k == zero ? 1.0 + (-1.0) * (x[k] * x[k]) : 0.5 * (1.0 + p[k] * x[k]));
      }
      store(a, value);
    }
  } else {
    // Tensor-product Lagrange: lines, Quad4/Quad9, Hex8/Hex27.
    for (int a = 0; a < n; ++a) {
      Dual value = constant(1.0);
      for (int k = 0; k < dim_; ++k) value = value * lagrange1d(x[k], nodes_[a][k], degree);
      store(a, value);
    }
  }
}

} // namespace systole::fem
