// The contact composite: hysteresis, order of the stages, momentum conservation, model selection.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dem/contact/model.hpp"

using namespace adem;
using namespace adem::contact;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

namespace {
PairConstants pair_1um() {
  Material m;
  Sphere s{1e-6, 2500.0};
  return make_pair(m, s, s);
}
Kinematics at_overlap(double delta, double r = 1e-6) {
  Kinematics k;
  k.n = Vec3::UnitX();
  k.delta = delta;
  k.lever_i = k.lever_j = r - 0.5 * delta;
  return k;
}
}  // namespace

TEST_CASE("JKR hysteresis: made at delta >= 0, kept down to -delta_C, broken below", "[model][jkr]") {
  const PairConstants pc = pair_1um();
  const JkrContact law;
  ContactHistory h;
  auto eval = [&](double d) { return law.evaluate(pc, at_overlap(d * pc.delta_C), h, 0.0); };
  CHECK_FALSE(eval(-0.5).in_contact);  // approaching: no force before touching
  CHECK_FALSE(eval(-1e-9).in_contact);
  const auto made = eval(0.0);
  CHECK(made.in_contact);
  CHECK(made.made);
  CHECK_THAT(made.normal_force / pc.F_C, WithinRel(-8.0 / 9.0, 1e-12));
  CHECK(eval(3.0).normal_force > 0.0);
  CHECK(eval(-0.5).in_contact);  // tensile neck
  const auto last = eval(-1.0);
  CHECK(last.in_contact);
  CHECK_THAT(last.normal_force / pc.F_C, WithinRel(-5.0 / 9.0, 1e-6));
  const auto broken = eval(-1.0 - 1e-9);
  CHECK_FALSE(broken.in_contact);
  CHECK(broken.broken);
  CHECK_FALSE(eval(-0.5).in_contact);  // must touch again to re-form
}

TEST_CASE("Hertz contact exists only in compression, and JKR with w = 0 resolves to Hertz", "[model][hertz]") {
  const PairConstants pc = pair_1um();
  const HertzContact law;
  ContactHistory h;
  CHECK_FALSE(law.evaluate(pc, at_overlap(-1e-10), h, 0.0).in_contact);
  const auto c = law.evaluate(pc, at_overlap(1e-8), h, 0.0);
  CHECK(c.in_contact);
  CHECK_THAT(c.normal_force, WithinRel(hertz::force(pc.R, pc.E, 1e-8), 1e-14));
  CHECK_FALSE(law.evaluate(pc, at_overlap(-1e-12), h, 0.0).in_contact);
  Material dry, sticky;
  dry.work_of_adhesion = 0.0;
  sticky.work_of_adhesion = 0.03;
  CHECK(std::holds_alternative<HertzContact>(make_contact_law(NormalModel::jkr, dry)));
  CHECK(std::holds_alternative<JkrContact>(make_contact_law(NormalModel::jkr, sticky)));
  CHECK(std::holds_alternative<HertzContact>(make_contact_law(NormalModel::hertz, sticky)));
  CHECK(adhesive(NormalModel::jkr, sticky));
  CHECK(!adhesive(NormalModel::jkr, dry));
  CHECK(!adhesive(NormalModel::hertz, sticky));
}

TEST_CASE("the dashpot resists approach and separation", "[model][damping]") {
  const PairConstants pc = pair_1um();
  const JkrContact law;
  ContactHistory h;
  Kinematics k = at_overlap(pc.delta_C);
  const double F_el = law.evaluate(pc, k, h, 0.0).normal_force;
  k.delta_rate = k.damping_rate = 0.1;  // approaching
  CHECK(law.evaluate(pc, k, h, 0.0).normal_force > F_el);
  k.delta_rate = k.damping_rate = -0.1;  // separating
  CHECK(law.evaluate(pc, k, h, 0.0).normal_force < F_el);
}

TEST_CASE("forces and torques conserve linear and angular momentum", "[model]") {
  Material m;
  const Sphere si{1e-6, 2500.0}, sj{1.7e-6, 2500.0};
  const PairConstants pc = make_pair(m, si, sj);
  const JkrContact law;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 xi(u(rng), u(rng), u(rng));
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double delta = (0.5 + 2.0 * (u(rng) + 1.0)) * pc.delta_C;
    const double dist = si.radius + sj.radius - delta;
    const Vec3 xj = xi * 1e-6 + dist * dir;
    const Vec3 xi_m = xi * 1e-6;
    const Vec3 vi(u(rng), u(rng), u(rng)), vj(u(rng), u(rng), u(rng));
    const Vec3 wi = 1e5 * Vec3(u(rng), u(rng), u(rng)), wj = 1e5 * Vec3(u(rng), u(rng), u(rng));
    const Kinematics k = sphere_sphere(xj - xi_m, dist, vi * 1e-2, vj * 1e-2, wi, wj, si.radius, sj.radius);
    ContactHistory h;
    h.in_contact = true;
    h.sliding_spring = 1e-9 * Vec3(u(rng), u(rng), u(rng));
    h.rolling_spring = 1e-9 * Vec3(u(rng), u(rng), u(rng));
    h.twisting_angle = 1e-3 * u(rng);
    const ContactForces c = law.evaluate(pc, k, h, 1e-9);
    REQUIRE(c.in_contact);
    // total angular momentum change about the origin: x_i × F_i + x_j × (-F_i) + T_i + T_j = 0
    const Vec3 L = xi_m.cross(c.force_i) + xj.cross(-c.force_i) + c.torque_i + c.torque_j;
    const double scale = c.force_i.norm() * dist + c.torque_i.norm() + c.torque_j.norm();
    CHECK(L.norm() <= 1e-12 * scale);
    // tangential force lies in the tangent plane, springs stay in it
    CHECK(std::abs(c.tangential_force.dot(k.n)) <= 1e-12 * (c.tangential_force.norm() + 1e-30));
    CHECK(std::abs(h.sliding_spring.dot(k.n)) <= 1e-12 * (h.sliding_spring.norm() + 1e-30));
    CHECK(std::abs(h.rolling_spring.dot(k.n)) <= 1e-12 * (h.rolling_spring.norm() + 1e-30));
  }
}

TEST_CASE("sphere-sphere kinematics: signs of the overlap rate and the contact-point slip", "[kinematics]") {
  const double r = 1e-6;
  // i at the origin, j along +x, approaching each other
  Kinematics k = sphere_sphere(Vec3(1.9e-6, 0, 0), 1.9e-6, Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3::Zero(), Vec3::Zero(), r, r);
  CHECK_THAT(k.delta, WithinRel(0.1e-6, 1e-9));
  CHECK_THAT(k.delta_rate, WithinRel(2.0, 1e-14));
  // i spinning about +z: its contact point (at +x) moves along +y
  k = sphere_sphere(Vec3(2e-6, 0, 0), 2e-6, Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 1e6), Vec3::Zero(), r, r);
  CHECK_THAT(k.v_slip.y(), WithinRel(1.0, 1e-12));
  // plane below a sphere: n points down, approach rate positive when falling
  k = sphere_plane(0.9e-6, Vec3::UnitZ(), Vec3(0, 0, -2), Vec3::Zero(), r);
  CHECK(k.n.z() == -1.0);
  CHECK_THAT(k.delta, WithinRel(0.1e-6, 1e-9));
  CHECK_THAT(k.delta_rate, WithinRel(2.0, 1e-14));
}
