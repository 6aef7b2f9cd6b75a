// The two-particle balance and its closed-form lines against the contact laws they come from (docs/equilibrium.md).
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/common/error.hpp"
#include "dem/contact/hertz.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"
#include "equilibrium/balance.hpp"

using namespace adem::equilibrium;
using adem::contact::pi;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double deg = pi / 180.0;

Problem equal_spheres(double r, RollingModel model = RollingModel::dem, bool hertz = false) {
  adem::twobody::PairSetup s;  // docs/physics.md defaults: E = 1e8 Pa, σ = 0.33, ω = 30 mJ/m², μ = 0.3, θ_crit = 0.01
  s.sphere_i.radius = s.sphere_j.radius = r;
  if (hertz) s.model = adem::contact::NormalModel::hertz;
  return make_problem(s, 0.0, Lever::radius, model);
}

Problem only(Problem p, Limit l) {
  p.sliding = l == Limit::sliding;
  p.rolling = l == Limit::rolling;
  return p;
}
}  // namespace

TEST_CASE("balance: loads, capacities and the contact laws they call", "[equilibrium]") {
  const Problem p = equal_spheres(1e-6);
  const double F_C = p.pc.F_C;
  CHECK_THAT(F_C, WithinRel(1.5 * pi * 0.03 * 0.5e-6, 1e-14));
  SECTION("force and torque balance of p1") {
    const Loads l = loads(p, 30 * deg, 2.0 * F_C);
    CHECK_THAT(l.N, WithinRel(2.0 * F_C * std::cos(30 * deg), 1e-15));
    CHECK_THAT(l.T, WithinRel(F_C, 1e-14));  // 2F_C·sin30°
    CHECK_THAT(l.M, WithinRel(l.T * p.r1, 1e-15));
    CHECK_THAT(l.f_front + l.f_rear, WithinRel(l.N, 1e-14));
    CHECK_THAT((l.f_front - l.f_rear) * l.a, WithinRel(l.M, 1e-14));
    Problem q = p;
    q.direction = 20 * deg;  // a tilted force acts like a steeper contact: ψ = θ + β
    CHECK_THAT(loads(q, 10 * deg, F_C).N, WithinRel(loads(p, 30 * deg, F_C).N, 1e-14));
  }
  SECTION("capacities are the DEM's limits") {
    for (double N_over : {-0.9, 0.0, 0.5, 3.0, 100.0}) {
      const double N = N_over * F_C;
      const double x = adem::contact::jkr::contact_radius_ratio_from_load(N_over);
      CHECK(sliding_capacity(p, N) == adem::contact::sliding::critical_force(p.pc.friction, N, F_C));
      CHECK(rolling_capacity(p, N) == adem::contact::rolling::stiffness(F_C, x) * p.pc.xi_crit);
      CHECK_THAT(contact_radius(p, N), WithinRel(x * p.pc.a0, 1e-15));
    }
    // Unloaded: k_r = 4F_C, ξ_crit = θ_crit·R, F_crit = 2μF_C.
    CHECK_THAT(rolling_capacity(p, 0.0), WithinRel(4.0 * F_C * 0.01 * p.pc.R, 1e-14));
    CHECK_THAT(sliding_capacity(p, 0.0), WithinRel(2.0 * 0.3 * F_C, 1e-15));
  }
  SECTION("contact-point lever r_1 - δ/2 with the JKR overlap of the load") {
    Problem q = p;
    q.lever = Lever::contact_point;
    const double N = 2.0 * F_C;
    const double x = adem::contact::jkr::contact_radius_ratio_from_load(2.0);
    CHECK_THAT(lever_arm(q, N), WithinRel(p.r1 - 0.5 * adem::contact::jkr::overlap_ratio(x) * p.pc.delta_C, 1e-14));
  }
  SECTION("Hertz load inversion") {
    const Problem h = equal_spheres(1e-6, RollingModel::pressure, true);
    CHECK(h.pc.F_C == 0.0);
    for (double N : {1e-12, 1e-9, 1e-6}) {
      const double d = hertz_overlap_from_load(h.pc.R, h.pc.E, N);
      CHECK_THAT(adem::contact::hertz::force(h.pc.R, h.pc.E, d), WithinRel(N, 1e-13));
      CHECK_THAT(contact_radius(h, N), WithinRel(std::cbrt(3.0 * N * h.pc.R / (4.0 * h.pc.E)), 1e-13));
    }
  }
}

TEST_CASE("closed forms: sliding line F = 2muF_C/(sin - mu cos)", "[equilibrium]") {
  const Problem p = only(equal_spheres(10e-6), Limit::sliding);
  const double mu = p.pc.friction, F_C = p.pc.F_C;
  SECTION("at 90 deg a purely tangential force slides at 2 mu F_C (acceptance 2)") {
    CHECK_THAT(sliding_line_force(mu, F_C, pi / 2.0), WithinRel(2.0 * mu * F_C, 1e-15));
  }
  SECTION("the line is where the sliding margin vanishes") {
    for (double t = 17.0; t <= 90.0; t += 0.5) {
      const double F = sliding_line_force(mu, F_C, t * deg);
      CHECK_THAT(margins(p, t * deg, F).sliding, WithinAbs(0.0, 1e-12));
      CHECK(margins(p, t * deg, 0.99 * F).holds);
      CHECK_FALSE(margins(p, t * deg, 1.01 * F).holds);
    }
  }
  SECTION("below tan(theta) = mu sliding never limits") {
    CHECK(std::isinf(sliding_line_force(mu, F_C, std::atan(mu) - 1e-9)));
    CHECK(margins(p, std::atan(mu) - 1e-3, 1e6 * F_C).holds);
  }
}

TEST_CASE("closed forms: rolling line of the DEM law F = 4cF_C(sin + c cos)/sin^2", "[equilibrium]") {
  for (double r : {1e-6, 10e-6, 50e-6}) {
    const Problem p = only(equal_spheres(r), Limit::rolling);
    const double F_C = p.pc.F_C, c = p.pc.xi_crit / p.r1;
    CHECK_THAT(c, WithinRel(0.01 / 2.0, 1e-14));  // θ_crit·R/r_p, R = r_p/2
    for (double t = 0.25; t <= 90.0; t += 0.25) {
      const double F = rolling_line_force(F_C, c, t * deg);
      CHECK_THAT(margins(p, t * deg, F).rolling, WithinAbs(0.0, 1e-12));
      CHECK(margins(p, t * deg, 0.99 * F).holds);
      CHECK_FALSE(margins(p, t * deg, 1.01 * F).holds);
    }
    CHECK_THAT(rolling_line_force(F_C, c, pi / 2.0), WithinRel(4.0 * c * F_C, 1e-15));
    CHECK(std::isinf(rolling_line_force(F_C, c, 0.0)));
  }
}

TEST_CASE("lines as theta_max(F): consistent with the closed forms and with the paper's description", "[equilibrium]") {
  const Problem p = equal_spheres(10e-6);
  const double F_C = p.pc.F_C, mu = p.pc.friction, c = p.pc.xi_crit / p.r1;
  SECTION("max_angle inverts the closed forms") {
    for (double t : {20.0, 30.0, 45.0, 60.0, 89.0}) {
      CHECK_THAT(max_angle(p, Limit::sliding, sliding_line_force(mu, F_C, t * deg)), WithinRel(t * deg, 1e-12));
      CHECK_THAT(max_angle(p, Limit::rolling, rolling_line_force(F_C, c, t * deg)), WithinRel(t * deg, 1e-12));
    }
    CHECK(max_angle(p, Limit::sliding, 0.5 * 2.0 * mu * F_C) == pi / 2.0);  // light loads hold even at 90°
  }
  SECTION("rolling breaks before sliding, and the rolling line goes to theta -> 0 as F grows (acceptance 2)") {
    double prev = pi;
    for (double F_over = 1e-3; F_over <= 1e4; F_over *= 1.5) {
      const double tr = max_angle(p, Limit::rolling, F_over * F_C);
      CHECK(tr <= max_angle(p, Limit::sliding, F_over * F_C));
      CHECK(tr <= prev);
      prev = tr;
    }
    CHECK(max_angle(p, Limit::rolling, 1e4 * F_C) < 0.05 * deg);
  }
  SECTION("in units of F_C the DEM's rolling line does not depend on the size (xi_crit = theta_crit R)") {
    const Problem small = equal_spheres(1e-6), big = equal_spheres(50e-6);
    for (double F_over : {0.01, 0.1, 1.0, 10.0})
      CHECK_THAT(max_angle(small, Limit::rolling, F_over * small.pc.F_C),
                 WithinRel(max_angle(big, Limit::rolling, F_over * big.pc.F_C), 1e-12));
  }
  SECTION("the pressure view's rolling lines shift to smaller angles with size (a/r_p ~ r_p^(-1/3))") {
    double prev = pi;
    for (double r : {1e-6, 10e-6, 50e-6}) {
      const Problem q = equal_spheres(r, RollingModel::pressure);
      const double t = max_angle(q, Limit::rolling, 0.5 * q.pc.F_C);
      CHECK(t < prev);
      prev = t;
      // At the line the rear force is exactly -F_C (the rim's adhesion carries the torque).
      CHECK_THAT(loads(q, t, 0.5 * q.pc.F_C).f_rear, WithinRel(-q.pc.F_C, 1e-9));
    }
  }
}

TEST_CASE("the Hertz line: no tension at the rear, tan(theta) <= a_H/r_p", "[equilibrium][hertz]") {
  for (double r : {1e-6, 10e-6, 50e-6}) {
    const Problem h = equal_spheres(r, RollingModel::pressure, true);
    for (double t : {0.5, 1.0, 2.5, 10.0}) {
      // hertz_line_force is the smallest load that holds at θ: the rear force vanishes there.
      const double F = hertz_line_force(h.pc.E, h.pc.R, h.r1, t * deg);
      CHECK_THAT(loads(h, t * deg, F).f_rear, WithinAbs(0.0, 1e-12 * F));
      CHECK_THAT(max_angle(h, Limit::rolling, F), WithinRel(t * deg, 1e-12));
      CHECK(margins(h, t * deg, 1.01 * F).holds == (t * deg < std::atan(h.pc.friction)));
      CHECK_FALSE(margins(h, t * deg, 0.99 * F).holds);
    }
    // Without adhesion the DEM's rolling law has no resistance at all: only θ = 0 holds.
    const Problem hd = equal_spheres(r, RollingModel::dem, true);
    CHECK(max_angle(hd, Limit::rolling, 1e-6) < 1e-12);
    CHECK_FALSE(margins(hd, 1e-3 * deg, 1e-6).holds);
  }
  // The paper: "the particle without adhesion can only reach equilibrium in a tiny range of θ (< 2.5°)". With the
  // assumed E = 1e8 Pa this holds for the 50 µm particles up to F ≈ 8.8 F_C (tanθ = a_H/r_p, a_H ∝ F^(1/3)).
  const Problem h50 = equal_spheres(50e-6, RollingModel::pressure, true);
  const double F_C50 = equal_spheres(50e-6).pc.F_C;
  CHECK(max_angle(h50, Limit::rolling, 8.0 * F_C50) < 2.5 * deg);
  CHECK(max_angle(h50, Limit::rolling, 10.0 * F_C50) > 2.5 * deg);
  // Under its own weight (F = m g) the 50 µm Hertz particle holds only below 0.2°.
  const double weight50 = adem::contact::Sphere{50e-6, 2500.0}.mass() * adem::contact::gravity;
  CHECK(max_angle(h50, Limit::rolling, weight50) < 0.2 * deg);
}

TEST_CASE("margins and the closest limit", "[equilibrium]") {
  const Problem p = equal_spheres(1e-6);
  const double F_C = p.pc.F_C, c = p.pc.xi_crit / p.r1;
  const double F = 0.9 * rolling_line_force(F_C, c, 40 * deg);
  const Margins m = margins(p, 40 * deg, F);
  CHECK(m.holds);
  CHECK(m.closest == Limit::rolling);
  CHECK(m.rolling > 0.0);
  CHECK(m.rolling < 0.2);
  CHECK(m.sliding > m.rolling);
  CHECK(m.pull_off == 1.0);  // compressed: no tension demanded
  // A force pulling away from the contact: pull-off is the closest limit.
  Problem q = p;
  q.rolling = q.sliding = false;
  q.direction = 60 * deg;
  CHECK_FALSE(margins(q, 90 * deg, 1.5 * F_C / std::cos(30 * deg)).holds);
  CHECK(margins(q, 90 * deg, 1.5 * F_C / std::cos(30 * deg)).closest == Limit::pull_off);
}

TEST_CASE("option parsing", "[equilibrium]") {
  CHECK(parse_lever("lever", "contact-point") == Lever::contact_point);
  CHECK(parse_rolling_model("rolling_model", "pressure") == RollingModel::pressure);
  CHECK_THROWS_AS(parse_lever("lever", "arm"), adem::InputError);
  CHECK_THROWS_AS(parse_rolling_model("rolling_model", "magic"), adem::InputError);
}
