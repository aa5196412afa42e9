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

template <int Dim>
void Material::evaluate(const Eigen::Matrix<double, Dim, Dim>& F, Eigen::Matrix<double, Dim, Dim>& S,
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
  if (law == MaterialLaw::NeoHookean) {
    const double J = F.determinant();
    if (!(J > 0)) {
      std::ostringstream message;
      message << "neo-hookean: det F = " << J << " <= 0 (an element is inverted by the deformation)";
      throw DataError(message.str());
    }
    const Tensor Cinv = (F.transpose() * F).inverse();
    const double lnJ = std::log(J);
    S = m * (I - Cinv) + l * lnJ * Cinv;
    fillTangent([&](int i, int j, int k, int q) {
      return l * Cinv(i, j) * Cinv(k, q) + (m - l * lnJ) * (Cinv(i, k) * Cinv(j, q) + Cinv(i, q) * Cinv(j, k));
    });
    return;
  }
  const Tensor E = law == MaterialLaw::LinearElastic ? Tensor(0.5 * (F + F.transpose()) - I)
                                                     : Tensor(0.5 * (F.transpose() * F - I));
  S = l * E.trace() * I + 2 * m * E;
  fillTangent([&](int i, int j, int k, int q) {
    return l * I(i, j) * I(k, q) + m * (I(i, k) * I(j, q) + I(i, q) * I(j, k));
  });
}

template <int Dim>
double Material::energy(const Eigen::Matrix<double, Dim, Dim>& F) const {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const Tensor I = Tensor::Identity();
  const double l = lambda(), m = mu();
  if (law == MaterialLaw::NeoHookean) {
    const double J = F.determinant();
    if (!(J > 0)) throw DataError("neo-hookean: det F <= 0 (an element is inverted by the deformation)");
    // Plane strain: C33 = 1 adds 1 to tr C and to the 3 subtracted, so tr C - Dim either way.
    const double lnJ = std::log(J);
    return 0.5 * m * ((F.transpose() * F).trace() - Dim) - m * lnJ + 0.5 * l * lnJ * lnJ;
  }
  const Tensor E = law == MaterialLaw::LinearElastic ? Tensor(0.5 * (F + F.transpose()) - I)
                                                     : Tensor(0.5 * (F.transpose() * F - I));
  return 0.5 * l * E.trace() * E.trace() + m * E.squaredNorm();
}

template double Material::energy<2>(const Eigen::Matrix2d&) const;
template double Material::energy<3>(const Eigen::Matrix3d&) const;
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
