#pragma once
// The cell integrals of SolidModel for one cell of Dim dimensions and N nodes, with fixed-size
// Eigen types (the sizes are known per cell type: no heap allocation, loops the compiler can
// unroll). The shape functions come tabulated at the quadrature points (fem::TabulatedShapes);
// the Jacobian is formed per point from the reference coordinates X (total Lagrangian: X never
// moves, only the 2×2 or 3×3 inverse is computed per point).
//
// withCellKernel(type, f) calls f.template operator()<Dim, N>() for the type of a mesh cell.
#include "common/Error.hpp"
#include "common/fem/CellType.hpp"
#include "common/fem/TabulatedShapes.hpp"
#include "solid-solver/fe/Material.hpp"

#include <Eigen/Dense>

namespace systole::solid {

template <int Dim, int N>
struct ElementKernel {
  static constexpr int dofs = N * Dim;
  static constexpr int voigt = Dim == 2 ? 3 : 6;
  using Nodal = Eigen::Matrix<double, N, Dim>; ///< row a: node a's coordinates or displacement
  using Vector = Eigen::Matrix<double, dofs, 1>;
  using Matrix = Eigen::Matrix<double, dofs, dofs>;
  using Tensor = Eigen::Matrix<double, Dim, Dim>;

  /// ∇_X N (rows) and dV = w det J at point q of a cell with reference coordinates X.
  static double gradients(const fem::TabulatedShapes& shapes, int q, const Nodal& X, Nodal& G) {
    const Eigen::Map<const Nodal> dN(shapes.gradients[q].data());
    const Tensor J = X.transpose() * dN; // J_ik = dX_i/dξ_k
    G.noalias() = dN * J.inverse();      // ∇_X N_a = J^{-T} ∇_ξ N_a
    return shapes.rule->weights[q] * J.determinant();
  }

  /// Per quadrature point: ∇_X N (N × Dim, column-major), then dV.
  static constexpr int cachedPerPoint = N * Dim + 1;

  /// Fills `cache` (shapes.size() × cachedPerPoint numbers) for the cell at X.
  static void cacheGradients(const fem::TabulatedShapes& shapes, const Nodal& X, double* cache) {
    Nodal G;
    for (int q = 0; q < shapes.size(); ++q, cache += cachedPerPoint) {
      cache[N * Dim] = gradients(shapes, q, X, G);
      Eigen::Map<Nodal> stored(cache);
      stored = G;
    }
  }

  /// The internal force f (node-major: a × Dim + i) and, when K is given, its tangent, of the
  /// cell with reference coordinates X and nodal displacements U (f and K are overwritten).
  /// `cache`: the cell's cacheGradients, or nullptr to compute them from X. Throws DataError
  /// from the material (an inverted element).
  static void internalForce(const Material& material, const fem::TabulatedShapes& shapes,
                            const Nodal& X, const Nodal& U, Vector& f, Matrix* K,
                            const double* cache = nullptr) {
    const bool linear = material.geometricallyLinear();
    f.setZero();
    if (K) K->setZero();
    Nodal G;
    Tensor S;
    Eigen::Matrix<double, voigt, voigt> D;
    Eigen::Matrix<double, voigt, dofs> B;
    Eigen::Matrix<double, voigt, 1> Sv;
    Nodal fNodal = Nodal::Zero(); // without K: f_a,i = ∫ (Fk S ∇N_a)_i dV, which is Bᵀ S without B
    for (int q = 0; q < shapes.size(); ++q) {
      double dV;
      if (cache) {
        G = Eigen::Map<const Nodal>(cache + q * cachedPerPoint);
        dV = cache[q * cachedPerPoint + N * Dim];
      } else {
        dV = gradients(shapes, q, X, G);
      }
      const Tensor H = U.transpose() * G; // H_iJ = u_i,J; the material takes H, not F = I + H
      const Tensor Fk = linear ? Tensor::Identity() : Tensor(Tensor::Identity() + H);
      if (!K) {
        const Tensor P = Fk * (dV * material.stress<Dim>(H));
        fNodal.noalias() += G * P.transpose();
        continue;
      }
      material.evaluate<Dim>(H, S, D);
      // Kinematics: B maps nodal increments to Voigt strain increments δE (δε when linear).
      for (int I = 0; I < voigt; ++I) {
        const auto [p, r] = voigtPair(Dim, I);
        Sv[I] = S(p, r);
        for (int a = 0; a < N; ++a)
          for (int i = 0; i < Dim; ++i)
            B(I, a * Dim + i) = p == r ? Fk(i, p) * G(a, p) : Fk(i, p) * G(a, r) + Fk(i, r) * G(a, p);
      }
      f.noalias() += B.transpose() * (dV * Sv);
      const Eigen::Matrix<double, voigt, dofs> DB = dV * (D * B);
      K->noalias() += B.transpose().lazyProduct(DB);
      if (linear) continue;
      // Geometric stiffness: (∇N_a · S ∇N_b) δ_ik.
      const Eigen::Matrix<double, N, N> GSG = G * (dV * S) * G.transpose();
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b)
          for (int i = 0; i < Dim; ++i) (*K)(a * Dim + i, b * Dim + i) += GSG(a, b);
    }
    if (!K)
      for (int a = 0; a < N; ++a)
        for (int i = 0; i < Dim; ++i) f[a * Dim + i] = fNodal(a, i);
  }

  /// ∫ Ψ(F) dV of the cell.
  static double strainEnergy(const Material& material, const fem::TabulatedShapes& shapes,
                             const Nodal& X, const Nodal& U) {
    Nodal G;
    double sum = 0;
    for (int q = 0; q < shapes.size(); ++q) {
      const double dV = gradients(shapes, q, X, G);
      sum += dV * material.energy<Dim>(Tensor(U.transpose() * G));
    }
    return sum;
  }

  /// Consistent mass ∫ ρ N_a N_b δ_ik dV (overwritten) and the nodal integrals ∫ ρ N_a dV.
  static void mass(double density, const fem::TabulatedShapes& shapes, const Nodal& X, Matrix* M,
                   Eigen::Matrix<double, N, 1>& nodal) {
    nodal.setZero();
    if (M) M->setZero();
    Nodal G;
    for (int q = 0; q < shapes.size(); ++q) {
      const double dm = density * gradients(shapes, q, X, G);
      const Eigen::Map<const Eigen::Matrix<double, N, 1>> Nq(shapes.values[q].data());
      nodal += dm * Nq;
      if (!M) continue;
      const Eigen::Matrix<double, N, N> NN = dm * (Nq * Nq.transpose());
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b)
          for (int k = 0; k < Dim; ++k) (*M)(a * Dim + k, b * Dim + k) += NN(a, b);
    }
  }
};

/// Calls f.template operator()<Dim, N>() for a cell type of full dimension (2D or 3D).
template <class F>
void withCellKernel(fem::CellType type, F&& f) {
  using enum fem::CellType;
  switch (type) {
  case Tri3: return f.template operator()<2, 3>();
  case Tri6: return f.template operator()<2, 6>();
  case Quad4: return f.template operator()<2, 4>();
  case Quad8: return f.template operator()<2, 8>();
  case Quad9: return f.template operator()<2, 9>();
  case Tet4: return f.template operator()<3, 4>();
  case Tet10: return f.template operator()<3, 10>();
  case Hex8: return f.template operator()<3, 8>();
  case Hex20: return f.template operator()<3, 20>();
  case Hex27: return f.template operator()<3, 27>();
  default: throw Error("solid-fe: no cell kernel for " + fem::nameOf(type) + " cells");
  }
}

} // namespace systole::solid
