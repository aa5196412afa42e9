// CSM3 at the tolerance: h = 5 mm Tri6, Δt = 5 ms, 10 s (about 11 periods), Newmark.
// Asserted: tip uy mean, amplitude and frequency, and ux's amplitude, within 2 % of Turek & Hron
// (2006) (uy -63.607e-3 +- 65.160e-3 m, ux -14.305e-3 +- 14.305e-3 m, at 1.0995 Hz), measured
// over the last period as the benchmark does. Measured (h = 5 mm, Δt = 5 ms, 2 000 steps):
// uy -63.551e-3 +- 65.095e-3 at 1.0947 Hz, ux -14.282e-3 +- 14.282e-3 (0.1 %, 0.1 %, 0.44 %, 0.16 %).
#include "tests/solid-solver/fe/TurekHronCsm3.hpp"

#include <catch2/catch.hpp>

using namespace systole::solid;

TEST_CASE("CSM3: tip amplitude and frequency within 2 % of the reference", "[.long]") {
  test::Oscillation horizontal;
  const auto o = test::runCsm3(0.005, 0.005, 10.0, TimeScheme::Newmark, 1.0, &horizontal);
  std::cout << "CSM3 ux = " << horizontal.mean << " +- " << horizontal.amplitude << " at "
            << horizontal.frequency << " Hz (reference -14.305e-3 +- 14.305e-3 at 1.0995 Hz)\n";
  CHECK(o.frequency == Approx(1.0995).epsilon(0.02));
  CHECK(o.amplitude == Approx(65.160e-3).epsilon(0.02));
  CHECK(o.mean == Approx(-63.607e-3).epsilon(0.02));
  CHECK(horizontal.amplitude == Approx(14.305e-3).epsilon(0.02));
}
