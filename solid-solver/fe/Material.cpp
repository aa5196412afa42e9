#include "solid-solver/fe/Material.hpp"

#include "common/Error.hpp"

#include <cmath>
#include <sstream>

namespace systole::solid {

int voigtSize(int dim) { return dim == 2 ? 3 : 6; }

std::pair<int, int> voigtPair(int dim, int I) {
  static const std::pair<int, int> pairs2[] = {{0, 0}, {1, 1}, {0, 1}};
  static const std::pair<int, int> pairs3[] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
  return dim == 2 ? pairs2[I] : pairs3[I];
}

namespace {

// det F - 1 of F = I + H without forming F (the same cancellation as in E).
template <int Dim>
double detMinusOne(const Eigen::Matrix<double, Dim, Dim>& H) {
  if constexpr (Dim == 2) return H.trace() + H.determinant();
  const double t = H.trace();
  return t + 0.5 * (t * t - (H * H).trace()) + H.determinant();
}

// ln J of F = I + H; throws DataError for J <= 0 (an inverted element).
template <int Dim>
double logJacobian(const Eigen::Matrix<double, Dim, Dim>& H) {
  const double Jm1 = detMinusOne<Dim>(H);
  if (!(Jm1 > -1)) {
    std::ostringstream message;
    message << "neo-hookean: det F = " << 1 + Jm1 << " <= 0 (an element is inverted by the deformation)";
    throw DataError(message.str());
  }
  return std::log1p(Jm1);
}

} // namespace

template <int Dim>
Eigen::Matrix<double, Dim, Dim> Material::neoHookeanStress(const Eigen::Matrix<double, Dim, Dim>& H) const {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const Tensor I = Tensor::Identity();
  const double lnJ = logJacobian<Dim>(H);
  const Tensor E = greenLagrange<Dim>(H);
  return (I + 2 * E).inverse() * (2 * mu() * E + lambda() * lnJ * I); // μ(I - C⁻¹) + λ ln J C⁻¹, I - C⁻¹ = C⁻¹ 2E
}

template <int Dim>
void Material::evaluate(const Eigen::Matrix<double, Dim, Dim>& H, Eigen::Matrix<double, Dim, Dim>& S,
                        Eigen::Matrix<double, Dim == 2 ? 3 : 6, Dim == 2 ? 3 : 6>& D) const {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const Tensor I = Tensor::Identity();
  const double l = lambda(), m = mu();
  constexpr int nv = Dim == 2 ? 3 : 6;
  auto fillTangent = [&](auto&& C) {
    for (int A = 0; A < nv; ++A)
      for (int B = 0; B < nv; ++B) {
        const auto [i, j] = voigtPair(Dim, A);
        const auto [k, q] = voigtPair(Dim, B);
        D(A, B) = C(i, j, k, q);
      }
  };
  S = stress<Dim>(H);
  if (law == MaterialLaw::NeoHookean) {
    const double lnJ = logJacobian<Dim>(H);
    const Tensor Cinv = (I + 2 * greenLagrange<Dim>(H)).inverse();
    fillTangent([&](int i, int j, int k, int q) {
      return l * Cinv(i, j) * Cinv(k, q) + (m - l * lnJ) * (Cinv(i, k) * Cinv(j, q) + Cinv(i, q) * Cinv(j, k));
    });
    return;
  }
  fillTangent([&](int i, int j, int k, int q) {
    return l * I(i, j) * I(k, q) + m * (I(i, k) * I(j, q) + I(i, q) * I(j, k));
  });
}

template <int Dim>
double Material::energy(const Eigen::Matrix<double, Dim, Dim>& H) const {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const double l = lambda(), m = mu();
  if (law == MaterialLaw::NeoHookean) {
    // Plane strain: C33 = 1 adds 1 to tr C and to the 3 subtracted, so tr C - Dim = 2 tr E either way.
    const double lnJ = logJacobian<Dim>(H);
    return m * greenLagrange<Dim>(H).trace() - m * lnJ + 0.5 * l * lnJ * lnJ;
  }
  const Tensor E = law == MaterialLaw::LinearElastic ? Tensor(0.5 * (H + H.transpose())) : greenLagrange<Dim>(H);
  return 0.5 * l * E.trace() * E.trace() + m * E.squaredNorm();
}

template double Material::energy<2>(const Eigen::Matrix2d&) const;
template double Material::energy<3>(const Eigen::Matrix3d&) const;
template Eigen::Matrix2d Material::neoHookeanStress<2>(const Eigen::Matrix2d&) const;
template Eigen::Matrix3d Material::neoHookeanStress<3>(const Eigen::Matrix3d&) const;
template void Material::evaluate<2>(const Eigen::Matrix2d&, Eigen::Matrix2d&, Eigen::Matrix3d&) const;
template void Material::evaluate<3>(const Eigen::Matrix3d&, Eigen::Matrix3d&, Eigen::Matrix<double, 6, 6>&) const;

void Material::check(const std::string& where) const {
  if (!(youngModulus > 0))
    throw ConfigError(where + ": young-modulus must be > 0 Pa");
  if (!(poisson > -1 && poisson < 0.5)) {
    std::ostringstream message;
    message << where << ": poisson = " << poisson << " is outside (-1, 0.5): the " << nameOf(law)
            << " law is compressible (λ = Eν/((1+ν)(1-2ν)) is infinite at 0.5); use ν < 0.5, e.g. 0.49";
    throw ConfigError(message.str());
  }
  if (!(density >= 0)) throw ConfigError(where + ": density must be >= 0 kg/m^3");
}

MaterialLaw materialLawFromName(const std::string& name) {
  if (name == "linear-elastic") return MaterialLaw::LinearElastic;
  if (name == "saint-venant-kirchhoff") return MaterialLaw::StVenantKirchhoff;
  if (name == "neo-hookean") return MaterialLaw::NeoHookean;
  throw ConfigError("unknown material law '" + name +
                    "'; use linear-elastic, saint-venant-kirchhoff or neo-hookean");
}

std::string nameOf(MaterialLaw law) {
  switch (law) {
  case MaterialLaw::LinearElastic: return "linear-elastic";
  case MaterialLaw::StVenantKirchhoff: return "saint-venant-kirchhoff";
  case MaterialLaw::NeoHookean: return "neo-hookean";
  }
  return "?";
}

} // namespace systole::solid
