#pragma once
// Hyperelastic laws in the total Lagrangian form: second Piola–Kirchhoff stress S(F) and the
// material tangent ℂ = ∂S/∂E in Voigt notation (engineering shear strains). In 2D the solid is
// in plane strain: F, S, ℂ are the in-plane components (F33 = 1 makes them exact).
//  - linear-elastic: small strain, S = λ tr(ε) I + 2με with ε = sym(H) (used with the
//    linearized kinematics of SolidModel);
//  - saint-venant-kirchhoff: S = λ tr(E) I + 2μE, E = (FᵀF - I)/2;
//  - neo-hookean (compressible): S = μ(I - C⁻¹) + λ ln(J) C⁻¹ = C⁻¹(2μE + λ ln(J) I).
// The laws take the displacement gradient H = F - I, not F: E formed as (FᵀF - I)/2 subtracts 1
// from entries 1 + O(H) and keeps only about 1e-16/|E| of a small strain's digits: a round-off
// floor under Newton's residual, absolute (2.7e-11 N/m on the Turek-Hron flag), so small loads
// never reach the relative tolerance (at a 1 Pa traction: 3e-10 of the force scale; from H,
// 2e-15; tests/solid-solver/fe/StrainRoundOffTest.cpp).
#include <Eigen/Dense>

#include <string>

namespace systole::solid {

enum class MaterialLaw { LinearElastic, StVenantKirchhoff, NeoHookean };

struct Material {
  MaterialLaw law = MaterialLaw::StVenantKirchhoff;
  double youngModulus = 0; ///< E [Pa]
  double poisson = 0;      ///< ν [-], -1 < ν < 0.5 (compressible laws)
  double density = 0;      ///< ρ0 [kg/m³]

  double lambda() const { return youngModulus * poisson / ((1 + poisson) * (1 - 2 * poisson)); }
  double mu() const { return youngModulus / (2 * (1 + poisson)); }
  bool geometricallyLinear() const { return law == MaterialLaw::LinearElastic; }

  /// S and the Voigt tangent D at displacement gradient H = F - I (Dim = 2 or 3), fixed-size so
  /// the quadrature loops never allocate. Throws DataError when det F ≤ 0 for the Neo-Hookean law (an
  /// element turned inside out).
  template <int Dim>
  void evaluate(const Eigen::Matrix<double, Dim, Dim>& H, Eigen::Matrix<double, Dim, Dim>& S,
                Eigen::Matrix<double, Dim == 2 ? 3 : 6, Dim == 2 ? 3 : 6>& D) const;

  /// S alone, as evaluate() gives it: what a residual needs (the tangent costs more than S).
  /// Inline: a call per quadrature point cost as much as the 2D stress itself.
  template <int Dim>
  Eigen::Matrix<double, Dim, Dim> stress(const Eigen::Matrix<double, Dim, Dim>& H) const;

  /// The strain energy density Ψ(F) [J/m³] at H = F - I whose derivative evaluate() gives
  /// (S = ∂Ψ/∂E); plane strain in 2D. Throws DataError as evaluate() does.
  template <int Dim>
  double energy(const Eigen::Matrix<double, Dim, Dim>& H) const;

  /// Throws ConfigError "<where>: ..." for E ≤ 0, ν outside (-1, 0.5), ρ < 0.
  void check(const std::string& where) const;

private:
  template <int Dim>
  Eigen::Matrix<double, Dim, Dim> neoHookeanStress(const Eigen::Matrix<double, Dim, Dim>& H) const;
};

/// The Green–Lagrange strain E = (H + Hᵀ + HᵀH)/2 of the displacement gradient H = F - I: the
/// same as (FᵀF - I)/2 without its cancellation (accurate to round-off relative to |H| + |H|²).
template <int Dim>
EIGEN_STRONG_INLINE Eigen::Matrix<double, Dim, Dim> greenLagrange(const Eigen::Matrix<double, Dim, Dim>& H) {
  return 0.5 * (H + H.transpose() + H.transpose() * H);
}

template <int Dim>
EIGEN_STRONG_INLINE Eigen::Matrix<double, Dim, Dim> Material::stress(const Eigen::Matrix<double, Dim, Dim>& H) const {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  if (law == MaterialLaw::NeoHookean) return neoHookeanStress<Dim>(H);
  const Tensor E = law == MaterialLaw::LinearElastic ? Tensor(0.5 * (H + H.transpose())) : greenLagrange<Dim>(H);
  return lambda() * E.trace() * Tensor::Identity() + 2 * mu() * E;
}

MaterialLaw materialLawFromName(const std::string& name);
std::string nameOf(MaterialLaw law);

/// Voigt index pairs: 2D (11, 22, 12), 3D (11, 22, 33, 12, 23, 13).
int voigtSize(int dim);
std::pair<int, int> voigtPair(int dim, int I);

} // namespace systole::solid
