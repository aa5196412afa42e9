// The tube law against hand-computed values, its inverse, its derivatives and the two consequences
// the fluid relies on (wave speed, Riemann-invariant integral).
#include "common/tube/TubeLaw.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using systole::tube::TubeLaw;
using systole::tube::TubeLawParameters;

// Benchmark values: E = 1e4, a0 = 1, p0 = 0, so r0 = 1/sqrt(π) = 0.5641895835 and
// 2β = E / r0 = 1e4 sqrt(π) = 17724.53850905516.
TEST_CASE("tube law matches hand-computed values", "[tube-law]") {
  const TubeLaw law(TubeLawParameters{});
  CHECK(law.radius() == Approx(0.5641895835477563).epsilon(1e-14));
  CHECK(law.stiffness() == Approx(8862.26925452758).epsilon(1e-14));
  CHECK(law.area(0.0) == Approx(1.0).epsilon(1e-15));
  // a(1000) = (17724.5385 / 16724.5385)² = 1.0597926...² = 1.1231598935
  CHECK(law.area(1000.0) == Approx(1.123159893539984).epsilon(1e-13));
  // a(-1000) = (17724.5385 / 18724.5385)² = 0.8960404742
  CHECK(law.area(-1000.0) == Approx(0.8960404741912608).epsilon(1e-13));
  // da/dp at p0 = a0 / β: the compliance of the undeformed tube.
  CHECK(law.areaDerivative(0.0) == Approx(1.0 / 8862.26925452758).epsilon(1e-13));
  // c(p0) is the Moens–Korteweg speed sqrt(E / (2 ρ r0)) for ρ = 1.
  CHECK(law.waveSpeed(0.0, 1.0) == Approx(94.13962637767148).epsilon(1e-13));
  CHECK(law.waveSpeed(0.0, 4.0) == Approx(94.13962637767148 / 2.0).epsilon(1e-13));
}

TEST_CASE("tube law with a non-zero reference pressure passes through (p0, a0)", "[tube-law]") {
  const TubeLaw law(TubeLawParameters{2.0e4, 2.5, 300.0});
  CHECK(law.area(300.0) == Approx(2.5).epsilon(1e-15));
  CHECK(law.pressure(2.5) == Approx(300.0).epsilon(1e-13));
  CHECK(law.area(400.0) > 2.5); // a higher pressure widens the tube
}

TEST_CASE("inverse tube law is consistent", "[tube-law]") {
  const TubeLaw law(TubeLawParameters{});
  for (double p : {-5000.0, -100.0, 0.0, 1.0, 250.0, 3000.0, 15000.0}) {
    CHECK(law.pressure(law.area(p)) == Approx(p).margin(1e-9));
  }
  for (double a : {0.3, 0.9, 1.0, 1.2, 4.0}) {
    CHECK(law.area(law.pressure(a)) == Approx(a).epsilon(1e-13));
  }
}

TEST_CASE("tube law derivatives match finite differences", "[tube-law]") {
  const TubeLaw law(TubeLawParameters{});
  const double rho = 1.3;
  for (double p : {-2000.0, 0.0, 700.0, 9000.0}) {
    const double h = 1e-3;
    const double dadp = (law.area(p + h) - law.area(p - h)) / (2 * h);
    const double dcdp = (law.waveSpeed(p + h, rho) - law.waveSpeed(p - h, rho)) / (2 * h);
    CHECK(law.areaDerivative(p) == Approx(dadp).epsilon(1e-8));
    CHECK(law.waveSpeedDerivative(p, rho) == Approx(dcdp).epsilon(1e-8));
    // c² = (a / ρ) dp/da: the wave speed is the law's, not an independent formula.
    CHECK(law.waveSpeed(p, rho) * law.waveSpeed(p, rho) ==
          Approx(law.area(p) / (rho * law.areaDerivative(p))).epsilon(1e-12));
  }
}

TEST_CASE("Riemann-invariant term equals 4 (c(p0) - c(p))", "[tube-law]") {
  // ∫_{a0}^{a(p)} c/a da, by Simpson's rule in p (da = a'(p) dp), against the closed form the
  // fluid's non-reflecting outlet uses.
  const TubeLaw law(TubeLawParameters{});
  const double rho = 1.0;
  auto integrand = [&](double q) {
    return law.waveSpeed(q, rho) / law.area(q) * law.areaDerivative(q);
  };
  for (double p : {-3000.0, 800.0, 6000.0}) {
    const int n = 2000;
    const double h = p / n;
    double sum = integrand(0.0) + integrand(p);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(k * h);
    const double integral = sum * h / 3.0;
    CHECK(integral ==
          Approx(4.0 * (law.waveSpeed(0.0, rho) - law.waveSpeed(p, rho))).epsilon(1e-10));
  }
}
