// The assumption behind the rigid flight (docs/deposition.md): a bound dimer in free flight whose internal
// motion has rung down moves as one rigid body. A spinning, tumbling JKR dimer under gravity is integrated with
// the deposition's contact composite (dem/twobody) and compared with core::RigidBody started from the fit of its
// state after the ring-down.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/core/rigid_body.hpp"
#include "dem/twobody/two_body.hpp"
#include "dem/twobody/experiments.hpp"

using namespace adem;

TEST_CASE("a quiet JKR dimer in free flight moves as the rigid body over 100 rad (1 million steps)", "[rigid]") {
  twobody::PairSetup s;
  s.sphere_i.radius = s.sphere_j.radius = 1e-6;
  s.material.work_of_adhesion = 1e-3;  // the Ad = 0.004 corner's material (1 um, 1 mJ/m^2)
  const contact::PairConstants pc = twobody::pair_constants(s);
  const double r = s.sphere_i.radius;
  const Vec3 g(0.0, 0.0, -9.81);
  // Touching at the zero-load JKR overlap, the pair turning at Ω (off the principal axes: it tumbles) with spins
  // Ω, and moving up at 0.1 m/s: a rigid motion up to the centripetal stretch, which rings down first.
  const double d = 2.0 * r - pc.a0 * pc.a0 / (3.0 * pc.R);  // JKR zero-load overlap δ0 = a0²/(3R)
  const Vec3 om(3e4, 1e4, 4e4);
  twobody::Body a = twobody::make_body(s.sphere_i, Vec3(0, 0, 1e-3), Vec3(0, 0, 0.1));
  twobody::Body b = twobody::make_body(s.sphere_j, Vec3(d, 0, 1e-3), Vec3(0, 0, 0.1));
  const Vec3 c = 0.5 * (a.x + b.x);
  a.v += om.cross(a.x - c);
  b.v += om.cross(b.x - c);
  a.w = b.w = om;
  a.force_ext = a.mass * g;
  b.force_ext = b.mass * g;
  twobody::TwoBody tb(twobody::contact_law(s), pc, a, b);
  const double dt = twobody::time_step(s, 1.0);
  auto fit_now = [&] {
    const auto& p = tb.body_i();
    const auto& q = tb.body_j();
    return core::fit_rigid_motion({p.x, q.x}, {p.v, q.v}, {p.w, q.w}, {p.mass, q.mass}, {r, r});
  };
  // Ring down for 20 us (the JKR oscillation period is 0.3 us; the dashpot damps it in a few).
  const double ring = 2e-5;
  while (tb.time() < ring) tb.step(dt);
  REQUIRE(tb.contact().in_contact);
  const core::RigidFit fit = fit_now();
  INFO("residual after the ring-down " << fit.residual << " m/s");
  REQUIRE(fit.residual < 1e-4);  // below the sleep speed of this material (6.7e-4 m/s)
  const core::RigidBody body(fit, fit.x_c, tb.time(), g);
  // Fly 2 ms more (a flight of the Ad = 0.004 corner: ~100 rad turned, ~1 million steps), then compare.
  const double t1 = tb.time() + 2e-3;
  while (tb.time() < t1) tb.step(dt);
  REQUIRE(tb.contact().in_contact);
  const double t = tb.time();
  const double pos_err = std::max((body.member_position(0, t) - tb.body_i().x).norm(),
                                  (body.member_position(1, t) - tb.body_j().x).norm());
  const double vel_err = std::max((body.member_velocity(0, t) - tb.body_i().v).norm(),
                                  (body.member_velocity(1, t) - tb.body_j().v).norm());
  const double spin_err = std::max((body.omega(t) - tb.body_i().w).norm(), (body.omega(t) - tb.body_j().w).norm());
  INFO("turned " << om.norm() * (t - ring) << " rad; position error " << pos_err / r << " r_p, velocity error "
                 << vel_err << " m/s, spin error x r " << spin_err * r << " m/s");
  // Measured: 1.1e-3 r_p, 9e-6 m/s, 1.1e-4 m/s (the DEM dimer's spins precess slightly off the rigid Ω). The
  // bounds: 0.01 r_p in position (a fifth of the default neighbour skin, 0.05 r_p); the sleep speed of this
  // material (6.7e-4 m/s), the motion a sleeper gives up, in velocity and rim speed.
  CHECK(pos_err < 0.01 * r);
  CHECK(vel_err < 6.7e-4);
  CHECK(spin_err * r < 6.7e-4);
}
