// Flight against flight (dem/core/flight_reach.hpp): the reach time of two straight relative motions, the
// periodic-image horizon, and the rule for rigid bodies (within reach is reaching, even while the centres
// separate), against their analytic values.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/core/flight_reach.hpp"

using namespace adem;
using namespace adem::core;
using Catch::Matchers::WithinRel;

TEST_CASE("flight reach: approaching head-on, |d0 + dv t| = D at t = (|d0| - D)/|dv|", "[flight]") {
  // 10 um apart along x, closing at 2 m/s, reach 3 um: t = 7 um / 2 m/s = 3.5 us.
  const FlightReach r = reach_between(Vec3(10e-6, 0, 0), Vec3(-2.0, 0, 0), 3e-6, 1.0, false);
  CHECK_THAT(r.tau, WithinRel(3.5e-6, 1e-12));
  // horizon: (L - |d0_xy| - D)/|dv_xy| = (1 - 13e-6)/2
  CHECK_THAT(r.horizon, WithinRel((1.0 - 13e-6) / 2.0, 1e-12));
}

TEST_CASE("flight reach: an oblique pass at impact parameter b reaches only if b < D", "[flight]") {
  // d(t) = (x0 - u t, b, 0): |d|² = D² at u t = x0 - sqrt(D² - b²).
  const double x0 = 20e-6, u = 1.0, D = 3e-6;
  for (double b : {0.0, 1e-6, 2.9e-6}) {
    const FlightReach r = reach_between(Vec3(x0, b, 0), Vec3(-u, 0, 0), D, 1.0, false);
    CHECK_THAT(r.tau, WithinRel((x0 - std::sqrt(D * D - b * b)) / u, 1e-12));
  }
  CHECK(std::isinf(reach_between(Vec3(x0, 3.1e-6, 0), Vec3(-u, 0, 0), D, 1.0, false).tau));  // passes by
}

TEST_CASE("flight reach: separating or at rest two spheres never reach, within reach and closing they reach now", "[flight]") {
  CHECK(std::isinf(reach_between(Vec3(10e-6, 0, 0), Vec3(2.0, 0, 0), 3e-6, 1.0, false).tau));
  CHECK(std::isinf(reach_between(Vec3(10e-6, 0, 0), Vec3(0, 0, 0), 3e-6, 1.0, false).tau));
  CHECK(std::isinf(reach_between(Vec3(10e-6, 0, 0), Vec3(0, 0, 0), 3e-6, 1.0, false).horizon));  // no drift
  CHECK(reach_between(Vec3(2e-6, 0, 0), Vec3(-1.0, 0, 0), 3e-6, 1.0, false).tau == 0.0);
  // within reach but separating: spheres only move apart
  CHECK(std::isinf(reach_between(Vec3(2e-6, 0, 0), Vec3(1.0, 0, 0), 3e-6, 1.0, false).tau));
}

TEST_CASE("flight reach: a rigid body within reach reaches now even while the centres separate", "[flight][rigid]") {
  // The case of the Ad = 0.004 failure: centres within reach, moving apart; a member of the dimer can turn onto
  // the other flight, so the flight must end now.
  CHECK(reach_between(Vec3(2e-6, 0, 0), Vec3(1.0, 0, 0), 3e-6, 1.0, true).tau == 0.0);
  CHECK(reach_between(Vec3(2e-6, 0, 0), Vec3(0, 0, 0), 3e-6, 1.0, true).tau == 0.0);
  // outside reach, the rigid rule is the ordinary one
  CHECK(std::isinf(reach_between(Vec3(10e-6, 0, 0), Vec3(2.0, 0, 0), 3e-6, 1.0, true).tau));
  CHECK_THAT(reach_between(Vec3(10e-6, 0, 0), Vec3(-2.0, 0, 0), 3e-6, 1.0, true).tau, WithinRel(3.5e-6, 1e-12));
}

TEST_CASE("flight reach: the periodic-image horizon is never negative", "[flight]") {
  // |d0_xy| + D > L: another image may already be within reach, so the horizon is now.
  CHECK(reach_between(Vec3(0.6, 0, 0), Vec3(0, 1.0, 0), 0.5, 1.0, false).horizon == 0.0);
}
