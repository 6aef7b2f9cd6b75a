// Head-on collisions integrated with the contact composite (docs/physics.md, "Normal dissipation"; docs/validation.md).
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/contact/jkr.hpp"
#include "dem/twobody/experiments.hpp"

using namespace adem;
using namespace adem::twobody;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

namespace {
PairSetup non_adhesive(double e, bool plane) {
  PairSetup s;
  s.material.work_of_adhesion = 0.0;
  s.material.restitution = e;
  s.plane = plane;
  return s;
}
}  // namespace

TEST_CASE("non-adhesive restitution equals the requested e within 2% for 0.1-10 m/s", "[collision]") {
  for (bool plane : {false, true}) {
    for (double e : {0.3, 0.5, 0.7, 0.9}) {
      for (double v : {0.1, 0.3, 1.0, 3.0, 10.0}) {
        const CollisionResult r = collide(non_adhesive(e, plane), v);
        INFO((plane ? "sphere-plane" : "sphere-sphere") << " e = " << e << " v = " << v << " -> " << r.restitution);
        CHECK(r.outcome == "rebound");
        CHECK_THAT(r.restitution, WithinRel(e, 0.02));
      }
    }
  }
}

TEST_CASE("e = 1 and w = 0: kinetic energy is conserved to 1e-6", "[collision]") {
  for (bool plane : {false, true}) {
    PairSetup s = non_adhesive(1.0, plane);
    s.time_step_fraction = 0.005;
    for (double v : {0.1, 1.0, 10.0}) {
      const CollisionResult r = collide(s, v);
      INFO("v = " << v << " energy ratio - 1 = " << r.energy_ratio - 1.0);
      CHECK(std::abs(r.energy_ratio - 1.0) <= 1e-6);
    }
  }
}

TEST_CASE("undamped JKR sticking speed = sqrt(2W/m*) from the hysteresis energy, within 1%", "[collision][jkr]") {
  for (bool plane : {false, true}) {
    PairSetup s;
    s.material.restitution = 1.0;
    s.plane = plane;
    s.time_step_fraction = 0.005;
    const double v_theory = undamped_sticking_speed(pair_constants(s));
    REQUIRE(v_theory > 0.0);
    CHECK(collide(s, 0.97 * v_theory).stuck);
    CHECK_FALSE(collide(s, 1.03 * v_theory).stuck);
    // bisection to 0.1%
    double lo = 0.5 * v_theory, hi = 2.0 * v_theory;
    while (hi - lo > 1e-3 * v_theory) {
      const double mid = 0.5 * (lo + hi);
      (collide(s, mid).stuck ? lo : hi) = mid;
    }
    INFO((plane ? "sphere-plane" : "sphere-sphere") << ": measured " << 0.5 * (lo + hi) << ", theory " << v_theory);
    CHECK_THAT(0.5 * (lo + hi), WithinRel(v_theory, 0.01));
    // above the threshold the undamped rebound speed is sqrt(v² - v_s²)
    const double v = 2.0 * v_theory;
    CHECK_THAT(collide(s, v).rebound_speed, WithinRel(std::sqrt(v * v - v_theory * v_theory), 0.01));
  }
}

TEST_CASE("case-a particles (1 um, w = 30 mJ/m2, E = 1e8 Pa, e = 0.5) stick at 0.5 m/s and rebound at 10 m/s",
          "[collision][jkr][regression]") {
  PairSetup s;  // defaults are the paper's case a and the assumed E, σ, e of docs/physics.md
  CHECK(collide(s, 0.5).stuck);
  const CollisionResult fast = collide(s, 10.0);
  CHECK_FALSE(fast.stuck);
  CHECK(fast.restitution > 0.3);
  CHECK(fast.restitution < 0.5);  // adhesion takes some of the rebound energy
  // non-adhesive is rate independent; adhesive restitution grows with speed towards e
  CHECK(collide(s, 3.0).restitution < fast.restitution);
}

// The normal dashpot sees the end-of-step approach rate (contact/kinematics.hpp). Fed the half-step rate of velocity
// Verlet instead, the damped adhesive restitution has an error first order in dt: at 3 m/s, case a material, -2.8 %
// at the time-step fraction 0.02 and -5.4 % at 0.04 (measured before the predictor); with it -0.6 % and -1.3 %.
// The bound 1 % at 0.02 and 2 % at 0.04 fails for the half-step rate and leaves room for the O(dt) noise of the
// snap-in and break discontinuities (±0.1 %).
TEST_CASE("damped adhesive restitution converges in dt: within 1 % at fraction 0.02, 2 % at 0.04", "[collision][jkr]") {
  PairSetup fine;
  fine.time_step_fraction = 0.00125;
  for (double v : {3.0, 5.0}) {
    const double e0 = collide(fine, v).restitution;
    REQUIRE(e0 > 0.2);
    for (auto [fraction, tolerance] : {std::pair{0.02, 0.01}, std::pair{0.04, 0.02}}) {
      PairSetup s;
      s.time_step_fraction = fraction;
      const double e = collide(s, v).restitution;
      INFO("v = " << v << " m/s, fraction " << fraction << ": e = " << e << ", converged " << e0);
      CHECK_THAT(e, WithinRel(e0, tolerance));
    }
  }
}
