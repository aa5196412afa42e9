// CSM3 at the tolerance: h = 5 mm Tri6, Δt = 5 ms, 10 s (about 11 periods), Newmark.
// Asserted: tip uy mean, amplitude and frequency within 2 % of Turek & Hron (2006)
// (-63.607e-3 +- 65.160e-3 m at 1.0995 Hz); ux's amplitude within 5 % (a second-order effect of
// the rotation, more sensitive to the mesh).
#include "../solid-fe/TurekHronCsm3.hpp"

#include <catch2/catch.hpp>

using namespace systole::solid;

TEST_CASE("CSM3: tip amplitude and frequency within 2 % of the reference") {
  test::Oscillation horizontal;
  const auto o = test::runCsm3(0.005, 0.005, 10.0, TimeScheme::Newmark, 1.0, &horizontal);
  std::cout << "CSM3 ux = " << horizontal.mean << " +- " << horizontal.amplitude << " at "
            << horizontal.frequency << " Hz (reference -14.305e-3 +- 14.305e-3 at 1.0995 Hz)\n";
  CHECK(o.frequency == Approx(1.0995).epsilon(0.02));
  CHECK(o.amplitude == Approx(65.160e-3).epsilon(0.02));
  CHECK(o.mean == Approx(-63.607e-3).epsilon(0.02));
  CHECK(horizontal.amplitude == Approx(14.305e-3).epsilon(0.05));
}
