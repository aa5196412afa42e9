// Time integration on CSM3 (the Turek–Hron bar released from rest), coarse and short for CI:
// h = 10 mm Tri6, Δt = 5 ms, 2.5 s (about 2.7 periods). Reference frequency 1.0995 Hz and
// amplitude 65.160e-3 m (Turek & Hron 2006). Asserted: the frequency within 2 % (the issue's
// CSM3 tolerance; the period converges fast in h), the amplitude within 5 % (this coarse mesh
// is about 1.5 % too stiff; the 2 % check is the long test on h = 5 mm), and generalized-α
// with ρ∞ = 0.5 visibly damps where Newmark average acceleration does not.
#include "tests/solid-solver/fe/TurekHronCsm3.hpp"

#include <catch2/catch.hpp>

using namespace systole::solid;

TEST_CASE("CSM3 coarse: Newmark frequency and amplitude near the reference") {
  const auto o = test::runCsm3(0.01, 0.005, 2.5, TimeScheme::Newmark, 1.0);
  CHECK(o.frequency == Approx(1.0995).epsilon(0.02));
  CHECK(o.amplitude == Approx(65.160e-3).epsilon(0.05));
}

TEST_CASE("CSM3 coarse: generalized-alpha with rho = 0.5 damps the response") {
  const auto newmark = test::runCsm3(0.01, 0.02, 2.5, TimeScheme::Newmark, 1.0);
  const auto alpha = test::runCsm3(0.01, 0.02, 2.5, TimeScheme::GeneralizedAlpha, 0.5);
  // Both still oscillate at the bar's frequency (second-order accurate schemes, Δt = T/45)...
  CHECK(alpha.frequency == Approx(newmark.frequency).epsilon(0.03));
  // ... but the damping shows over the run: the range of all periods (the last one alone mixes
  // in the phase of the higher modes) is smaller.
  CHECK(alpha.envelope < newmark.envelope);
}
