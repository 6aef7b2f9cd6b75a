// Hertz relations and the normal dashpot (docs/physics.md).
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/contact/damping.hpp"
#include "dem/contact/hertz.hpp"

using namespace adem::contact;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

TEST_CASE("Hertz: F = (4/3) E sqrt(R) delta^(3/2), a = sqrt(R delta), F = dU/ddelta", "[hertz]") {
  const double R = 0.5e-6, E = 5.6e7;
  CHECK(hertz::force(R, E, -1e-9) == 0.0);
  CHECK(hertz::force(R, E, 0.0) == 0.0);
  const double d = 2e-8;
  CHECK_THAT(hertz::force(R, E, d), WithinRel(4.0 / 3.0 * E * std::sqrt(R) * std::pow(d, 1.5), 1e-14));
  CHECK_THAT(hertz::contact_radius(R, d), WithinRel(std::sqrt(R * d), 1e-15));
  // the Hertz relation F = 4Ea³/(3R)
  CHECK_THAT(hertz::force(R, E, d), WithinRel(4.0 * E * std::pow(hertz::contact_radius(R, d), 3) / (3.0 * R), 1e-13));
  const double h = 1e-13;
  CHECK_THAT((hertz::energy(R, E, d + h) - hertz::energy(R, E, d - h)) / (2 * h), WithinRel(hertz::force(R, E, d), 1e-7));
}

TEST_CASE("Marshall's alpha(e) fit", "[damping]") {
  CHECK(damping::alpha(1.0) == 0.0);  // e = 1: no dashpot at all
  CHECK_THAT(damping::alpha(0.0), WithinRel(1.2728, 1e-15));
  CHECK_THAT(damping::alpha(0.5), WithinRel(1.2728 - 4.2783 * 0.5 + 11.087 * 0.25 - 22.348 * 0.125 +
                                                27.467 * 0.0625 - 18.022 * 0.03125 + 4.8218 * 0.015625,
                                            1e-14));
  double prev = damping::alpha(0.0);
  for (int k = 1; k < 100; ++k) {  // monotone: more damping for smaller e
    const double a = damping::alpha(k / 100.0);
    CHECK(a < prev);
    CHECK(a > 0.0);
    prev = a;
  }
  // η_N = α sqrt(2 m* K_N): the single-particle mass for equal spheres
  CHECK_THAT(damping::normal_coefficient(0.5, 2.0, 3.0), WithinRel(0.5 * std::sqrt(12.0), 1e-15));
}
