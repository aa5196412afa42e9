#pragma once
// The tube law of the 1D elastic-tube benchmark (Degroote, Bruggeman, Haelterman, Vierendeels
// 2008): a thin elastic wall whose cross-section area follows the local pressure instantly,
// without inertia,
//
//     a(p) = a0 ((p0 - 2β) / (p - 2β))²,     β = E / (2 r0),   r0 = sqrt(a0 / π),
//
// so a(p0) = a0, and the law holds for p < 2β (a grows without bound as p → 2β). `youngModulus` is
// the benchmark's E: Young's modulus times a wall thickness of 1 m, so E / (2 r0) is a pressure.
//
// The fluid needs two consequences of the law, both exact for it:
//   wave speed   c(p)² = (a / ρ) dp/da = (2β - p) / (2ρ);  c(p0) = sqrt(E / (2 ρ r0)) when p0 = 0,
//                the Moens–Korteweg speed;
//   invariant    ∫_{a0}^{a(p)} c(a')/a' da' = 4 (c(p0) - c(p)),  the Riemann-invariant term.
// They live here, apart from both solvers, so the fluid's outlet condition, its monolithic
// reference and the solid's tube-wall-1d cannot disagree about the wall, and neither solver
// includes the other's headers.
#include <string>

namespace systole::yaml {
class Settings;
}

namespace systole::tube {

/// The wall of the tube. Defaults are the benchmark's values (SI units).
struct TubeLawParameters {
  double youngModulus = 1.0e4; ///< E [Pa·m], > 0 (key `young-modulus`)
  double area = 1.0;           ///< a0, area at the reference pressure [m²], > 0 (key `area`)
  double pressure = 0.0;       ///< p0, reference pressure [Pa], < E / r0 (key `pressure`)

  /// Reads `young-modulus`, `area`, `pressure` from the mapping `node` (each optional), recording
  /// range errors in the document's error list. Does not call finish(): the caller owns the
  /// mapping.
  static TubeLawParameters read(const yaml::Settings& node);
};

class TubeLaw {
public:
  /// Pre: youngModulus > 0, area > 0, pressure < 2β (TubeLawParameters::read checks all three).
  explicit TubeLaw(const TubeLawParameters& parameters);

  const TubeLawParameters& parameters() const { return parameters_; }
  /// r0 = sqrt(a0 / π) [m].
  double radius() const { return radius_; }
  /// β = E / (2 r0) [Pa]; the law is singular at p = 2β.
  double stiffness() const { return stiffness_; }

  /// a(p) [m²]. Pre: p < 2β (else the result is meaningless; callers check with valid()).
  double area(double pressure) const;
  /// da/dp = 2 a / (2β - p) [m²/Pa].
  double areaDerivative(double pressure) const;
  /// The inverse law p(a) = 2β + (p0 - 2β) sqrt(a0 / a) [Pa]. Pre: a > 0.
  double pressure(double area) const;
  /// True when p is finite and inside the law's domain p < 2β.
  bool valid(double pressure) const;

  /// Local wave speed c(p) = sqrt((2β - p) / (2ρ)) [m/s] for fluid density ρ [kg/m³].
  double waveSpeed(double pressure, double density) const;
  /// dc/dp = -1 / (4 ρ c(p)).
  double waveSpeedDerivative(double pressure, double density) const;

private:
  TubeLawParameters parameters_;
  double radius_;
  double stiffness_;
};

} // namespace systole::tube
