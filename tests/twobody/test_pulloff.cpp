// Displacement-controlled pull-off in the two-body DEM (docs/validation.md, "Two-particle runs").
#include <catch2/catch.hpp>

#include "dem/common/error.hpp"
#include "dem/twobody/experiments.hpp"

using namespace adem;
using namespace adem::twobody;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

TEST_CASE("pull-off: peak tension = F_C within 0.5%, break at -delta_C within 1%, snap-in -8/9 F_C", "[pulloff]") {
  for (bool plane : {false, true}) {
    for (double radius : {1e-6, 10e-6}) {
      PairSetup s;
      s.plane = plane;
      s.sphere_i.radius = s.sphere_j.radius = radius;
      const PulloffResult r = pulloff(s);
      INFO((plane ? "plane" : "sphere") << " r = " << radius);
      CHECK_THAT(r.peak_tension_over_fc, WithinRel(1.0, 0.005));
      CHECK_THAT(r.break_overlap_over_delta_c, WithinRel(-1.0, 0.01));
      CHECK_THAT(r.snap_in_force_over_fc, WithinAbs(-8.0 / 9.0, 0.01));
      CHECK(r.damping_force_over_fc <= 1.0001e-4);
    }
  }
}

TEST_CASE("pull-off refuses a non-adhesive pair", "[pulloff]") {
  PairSetup s;
  s.model = contact::NormalModel::hertz;
  CHECK_THROWS_AS(pulloff(s), InputError);
  s.model = contact::NormalModel::jkr;
  s.material.work_of_adhesion = 0.0;
  CHECK_THROWS_AS(pulloff(s), InputError);
}
