// The two-body bed on the production force pass (dem/twobody/two_body.hpp): the pair seen from either index gives
// the same motion, so the history mirroring of the deposition's pair loop (a pair listed from its larger index
// when the smaller one sleeps) is exercised and checked here.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/contact/jkr.hpp"
#include "dem/twobody/experiments.hpp"
#include "dem/twobody/two_body.hpp"

using namespace adem;
using namespace adem::twobody;

namespace {

// Sphere i on a fixed sphere j at the JKR zero-load overlap, the contact tilted by 30°, under a load that grows to
// a fraction of what rolls it (tangential, so the sliding, rolling and twisting springs all load up).
struct Run {
  Vec3 x, v, w;
  contact::ContactForces cf;
  contact::ContactHistory h;
  double xi_crit = 0.0, moved = 0.0;  // [m]: the rolling yield, and how far i's centre moved
};

Run roll_on_fixed(bool partner_first, double load_fraction) {
  PairSetup s;
  const contact::PairConstants pc = pair_constants(s);
  const double r = s.sphere_i.radius, delta0 = contact::jkr::overlap_ratio(1.0) * pc.delta_C;
  const double theta = std::acos(-1.0) / 6.0;
  const Vec3 up(std::sin(theta), 0.0, std::cos(theta));
  Body i = make_body(s.sphere_i, (2.0 * r - delta0) * up);
  Body j = make_body(s.sphere_j, Vec3::Zero());
  j.fixed = true;
  TwoBody bed(contact_law(s), pc, i, j, partner_first);
  const double M_crit = contact::rolling::stiffness(pc.F_C, 1.0) * pc.xi_crit;
  const Vec3 load = load_fraction * M_crit / r * Vec3(0.3, 1.0, -0.2).normalized();
  const double dt = time_step(s, 1e-3);
  for (int n = 0; n < 20000; ++n) {
    bed.body_i().force_ext = std::min(1.0, n / 10000.0) * load;
    bed.body_i().torque_ext = 0.1 * r * bed.body_i().force_ext.cross(up);
    bed.step(dt);
  }
  return {bed.body_i().x, bed.body_i().v, bed.body_i().w, bed.contact(), bed.history(), pc.xi_crit,
          (bed.body_i().x - i.x).norm()};
}

}  // namespace

TEST_CASE("bed: a pair evaluated from its larger index (mirrored history) moves as from its smaller one", "[bed]") {
  for (double fraction : {0.5, 3.0}) {  // below and beyond the rolling yield
    const Run a = roll_on_fixed(false, fraction), b = roll_on_fixed(true, fraction);
    INFO("load fraction " << fraction);
    REQUIRE(a.cf.in_contact);
    REQUIRE(b.cf.in_contact);
    const double scale = a.x.norm();
    CHECK((a.x - b.x).norm() < 1e-12 * scale);
    CHECK((a.v - b.v).norm() <= 1e-9 * a.v.norm() + 1e-300);
    CHECK((a.w - b.w).norm() <= 1e-9 * a.w.norm() + 1e-300);
    CHECK((a.cf.force_i - b.cf.force_i).norm() <= 1e-9 * a.cf.force_i.norm());
    CHECK((a.h.sliding_spring - b.h.sliding_spring).norm() <= 1e-9 * a.h.sliding_spring.norm() + 1e-300);
    CHECK((a.h.rolling_spring - b.h.rolling_spring).norm() <= 1e-9 * a.h.rolling_spring.norm() + 1e-300);
    CHECK(std::abs(a.h.twisting_angle - b.h.twisting_angle) <= 1e-9 * std::abs(a.h.twisting_angle) + 1e-300);
    // The springs are loaded (the comparison is not of zeros); below the yield the sphere stays, beyond it it
    // rolls off its place.
    CHECK(a.h.rolling_spring.norm() > 0.1 * a.xi_crit);
    if (fraction < 1.0) CHECK(a.moved < a.xi_crit);
    else CHECK(a.moved > 10.0 * a.xi_crit);
  }
}
