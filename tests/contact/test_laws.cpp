// Sliding, rolling and twisting laws: elastic response below the limits, saturation at them (docs/physics.md, "Sliding", "Rolling", "Twisting").
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/contact/constants.hpp"
#include "dem/contact/history.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"
#include "dem/contact/twisting.hpp"

using namespace adem;
using namespace adem::contact;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

TEST_CASE("Thornton-Yin limit F_crit = mu |F_ne + 2 F_C|", "[sliding]") {
  CHECK_THAT(sliding::critical_force(0.3, 0.0, 1.0), WithinRel(0.6, 1e-15));
  CHECK_THAT(sliding::critical_force(0.3, -1.0, 1.0), WithinRel(0.3, 1e-15));  // at pull-off: μ F_C
  CHECK_THAT(sliding::critical_force(0.3, 2.0, 1.0), WithinRel(1.2, 1e-15));
  CHECK_THAT(sliding::critical_force(0.3, 5.0, 0.0), WithinRel(1.5, 1e-15));   // Hertz: Coulomb
}

TEST_CASE("sliding spring: elastic below the limit, slips at it", "[sliding]") {
  const Vec3 n = Vec3::UnitX();
  const double k = 2.0, eta = 0.0, Fcrit = 1.0, dt = 1e-3;
  SECTION("below: F = -k xi, spring keeps the displacement") {
    Vec3 spring = Vec3::Zero();
    const Vec3 v(0, 0.4 / dt, 0);  // 0.4 m displacement in one step: |F| = 0.8 < 1
    const auto r = sliding::force(k, eta, Fcrit, n, v, spring, dt);
    CHECK_FALSE(r.slipping);
    CHECK_THAT(r.force.y(), WithinRel(-0.8, 1e-12));
    CHECK_THAT(spring.y(), WithinRel(0.4, 1e-12));
  }
  SECTION("at/above: |F| = F_crit, opposite to the slip, spring reset to F_crit/k") {
    Vec3 spring = Vec3::Zero();
    const Vec3 v(0, 0.3 / dt, 0.4 / dt);  // |ξ| = 0.5 -> trial |F| = 1.0 = F_crit
    const auto r = sliding::force(k, eta, Fcrit, n, v, spring, dt);
    CHECK(r.slipping);
    CHECK_THAT(r.force.norm(), WithinRel(Fcrit, 1e-12));
    CHECK(r.force.dot(v) < 0.0);
    CHECK_THAT(spring.norm(), WithinRel(Fcrit / k, 1e-12));
    // further slip keeps the force at the limit
    const auto r2 = sliding::force(k, eta, Fcrit, n, v, spring, dt);
    CHECK(r2.slipping);
    CHECK_THAT(r2.force.norm(), WithinRel(Fcrit, 1e-12));
  }
  SECTION("the dashpot opposes the sliding velocity") {
    Vec3 spring = Vec3::Zero();
    const auto r = sliding::force(0.0, 0.5, 10.0, n, Vec3(0, 1, 0), spring, 0.0);
    CHECK_THAT(r.force.y(), WithinRel(-0.5, 1e-15));
  }
}

TEST_CASE("springs follow the contact frame: tangent, same length", "[history]") {
  const Vec3 spring(0.0, 3.0, 4.0);
  const Vec3 n = Vec3(1.0, 0.2, -0.1).normalized();
  const Vec3 r = rotate_into_tangent_plane(spring, n);
  CHECK_THAT(r.dot(n), WithinAbs(0.0, 1e-14));
  CHECK_THAT(r.norm(), WithinRel(5.0, 1e-14));
  CHECK(rotate_into_tangent_plane(Vec3::Zero(), n).norm() == 0.0);
}

TEST_CASE("rolling: k_r = 4 F_C (a/a0)^(3/2), elastic below xi_crit, plastic beyond", "[rolling]") {
  CHECK_THAT(rolling::stiffness(2.0, 1.0), WithinRel(8.0, 1e-15));
  CHECK_THAT(rolling::stiffness(2.0, 4.0), WithinRel(64.0, 1e-15));
  const Vec3 n = Vec3::UnitX();
  const double k_r = 3.0, R = 0.5, xi_crit = 0.01, dt = 1e-3;
  const Vec3 omega_rel(0, 0, 1.0);  // Ω_i - Ω_j about z; v_L = -R Ω × n = -0.5 ŷ
  Vec3 spring = Vec3::Zero();
  SECTION("below: torque k_r n x xi, opposing the relative rotation") {
    const auto r = rolling::torque(k_r, 0.0, xi_crit, R, n, omega_rel * 10.0, spring, dt);  // |ξ| = 0.005
    CHECK_FALSE(r.plastic);
    CHECK_THAT(spring.norm(), WithinRel(0.005, 1e-12));
    CHECK_THAT(r.torque.norm(), WithinRel(k_r * 0.005, 1e-12));
    CHECK(r.torque.dot(omega_rel) < 0.0);
  }
  SECTION("beyond xi_crit: xi rescaled to xi_crit, torque saturates at k_r xi_crit") {
    const auto r = rolling::torque(k_r, 0.0, xi_crit, R, n, omega_rel * 30.0, spring, dt);  // |ξ| = 0.015
    CHECK(r.plastic);
    CHECK_THAT(spring.norm(), WithinRel(xi_crit, 1e-12));
    CHECK_THAT(r.torque.norm(), WithinRel(k_r * xi_crit, 1e-12));
    CHECK(r.torque.dot(omega_rel) < 0.0);
  }
  SECTION("the rolling dashpot also opposes the rotation") {
    const auto r = rolling::torque(0.0, 2.0, xi_crit, R, n, omega_rel, spring, 0.0);
    CHECK(r.torque.dot(omega_rel) < 0.0);
    CHECK_THAT(r.torque.norm(), WithinRel(2.0 * R * 1.0, 1e-14));
  }
}

TEST_CASE("twisting: M_t = -k_Q phi - eta_Q Omega_T, limited at M_t,crit", "[twisting]") {
  const Vec3 n = Vec3::UnitX();
  double angle = 0.0;
  SECTION("below") {
    const auto r = twisting::moment(2.0, 0.0, 1.0, n, Vec3(0.2, 5, 5), angle, 1.0);
    CHECK_FALSE(r.slipping);
    CHECK_THAT(r.moment, WithinRel(-0.4, 1e-14));  // only the component along n twists
  }
  SECTION("at the limit") {
    const auto r = twisting::moment(2.0, 0.0, 1.0, n, Vec3(-0.7, 0, 0), angle, 1.0);
    CHECK(r.slipping);
    CHECK_THAT(r.moment, WithinRel(1.0, 1e-14));
    CHECK_THAT(angle, WithinRel(-0.5, 1e-14));
  }
  CHECK_THAT(paper_twisting_limit_factor, WithinRel(3.0 * std::acos(-1.0) / 16.0, 1e-15));
}
