// JKR relations against their analytic values (docs/physics.md, "Normal force").
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "dem/contact/jkr.hpp"
#include "dem/contact/normal.hpp"
#include "dem/contact/pair.hpp"

using namespace adem::contact;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

namespace {
PairConstants case_a_pair() {
  Material m;  // defaults: E = 1e8 Pa, σ = 0.33, ω = 30 mJ/m²
  Sphere s{1e-6, 2500.0};
  return make_pair(m, s, s);
}
}  // namespace

TEST_CASE("JKR scales: F_C = 1.5*pi*w*R, a0 and delta_C from their definitions", "[jkr]") {
  const double R = 0.5e-6, E = 5.6e7, w = 0.03;
  const jkr::Scales s = jkr::scales(R, E, w);
  CHECK_THAT(s.F_C, WithinRel(1.5 * pi * w * R, 1e-15));
  CHECK_THAT(s.F_C, WithinRel(7.0685834705770345e-08, 1e-12));  // 1.5·π·0.03·0.5e-6
  CHECK_THAT(std::pow(s.a0, 3), WithinRel(9.0 * pi * w * R * R / (2.0 * E), 1e-14));
  CHECK_THAT(s.delta_C, WithinRel(s.a0 * s.a0 / (2.0 * std::cbrt(6.0) * R), 1e-15));
  // LAMMPS's "cohesion" is γ = ω/2 and its pull-off 3πγR: the same force.
  CHECK_THAT(s.F_C, WithinRel(3.0 * pi * (w / 2.0) * R, 1e-15));
}

TEST_CASE("JKR analytic points of the branch", "[jkr]") {
  SECTION("snap-in at delta = 0: x = (2/3)^(2/3), F = -(8/9) F_C") {
    CHECK_THAT(jkr::contact_radius_ratio(0.0), WithinRel(std::pow(2.0 / 3.0, 2.0 / 3.0), 1e-13));
    CHECK_THAT(jkr::force_ratio(jkr::contact_radius_ratio(0.0)), WithinRel(-8.0 / 9.0, 1e-12));
    CHECK_THAT(jkr::overlap_ratio(jkr_x_snap), WithinAbs(0.0, 1e-15));
  }
  SECTION("minimum force -F_C at x = 2^(-2/3)") {
    CHECK_THAT(jkr::force_ratio(jkr_x_min_force), WithinRel(-1.0, 1e-14));
    const double h = 1e-5;  // a minimum: neighbours are higher
    CHECK(jkr::force_ratio(jkr_x_min_force * (1 + h)) > -1.0);
    CHECK(jkr::force_ratio(jkr_x_min_force * (1 - h)) > -1.0);
  }
  SECTION("break at delta = -delta_C: x = 6^(-2/3), F = -(5/9) F_C") {
    CHECK_THAT(jkr::overlap_ratio(jkr_x_break), WithinRel(-1.0, 1e-14));
    CHECK_THAT(jkr::force_ratio(jkr_x_break), WithinRel(-5.0 / 9.0, 1e-13));
    CHECK_THAT(jkr::contact_radius_ratio(-1.0), WithinRel(jkr_x_break, 1e-7));
  }
  SECTION("zero force at x = 1, delta = (2/3) 6^(1/3) delta_C = 1.2114 delta_C") {
    CHECK_THAT(jkr::force_ratio(1.0), WithinAbs(0.0, 1e-15));
    CHECK_THAT(jkr::overlap_ratio(1.0), WithinRel(2.0 / 3.0 * std::cbrt(6.0), 1e-15));
    CHECK_THAT(jkr::overlap_ratio(1.0), WithinAbs(1.2114, 5e-5));
    CHECK_THAT(jkr::contact_radius_ratio(2.0 / 3.0 * std::cbrt(6.0)), WithinRel(1.0, 1e-13));
  }
}

TEST_CASE("JKR a(delta) closed form: round trips over the whole stable branch", "[jkr]") {
  SECTION("delta -> a -> delta to 1e-12, including the branch point") {
    double worst = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      // dense near d = -1, then out to 1000 δ_C
      const double t = k / 20000.0;
      const double d = -1.0 + 1001.0 * t * t * t;
      const double back = jkr::overlap_ratio(jkr::contact_radius_ratio(d));
      worst = std::max(worst, std::abs(back - d) / std::max(1.0, std::abs(d)));
    }
    for (double eps : {1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
      const double d = -1.0 + eps;
      worst = std::max(worst, std::abs(jkr::overlap_ratio(jkr::contact_radius_ratio(d)) - d));
    }
    CHECK(worst <= 1e-12);
  }
  SECTION("a -> delta -> a to 1e-10 from 1e-6 above the branch point (where da/ddelta is singular)") {
    double worst = 0.0;
    for (double eps : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
      const double x = jkr_x_break * (1.0 + eps);
      worst = std::max(worst, std::abs(jkr::contact_radius_ratio(jkr::overlap_ratio(x)) / x - 1.0));
    }
    for (int k = 0; k <= 20000; ++k) {
      const double x = jkr_x_break * 1.01 + (60.0 - jkr_x_break) * std::pow(k / 20000.0, 2);
      worst = std::max(worst, std::abs(jkr::contact_radius_ratio(jkr::overlap_ratio(x)) / x - 1.0));
    }
    CHECK(worst <= 1e-10);
  }
  SECTION("the stable root is the largest: a increases with delta") {
    double prev = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double x = jkr::contact_radius_ratio(-1.0 + 0.01 * k);
      CHECK(x > prev);
      prev = x;
    }
  }
}

TEST_CASE("JKR a(delta) from a starting point (Newton) agrees with the closed form", "[jkr]") {
  auto closed = [](double d) { return std::sqrt(jkr::contact_radius_ratio(d)); };
  SECTION("from the root perturbed by 1e-12 to a factor 10, over -1 <= d <= 1e6, within 1e-15") {
    double worst = 0.0;
    for (int k = 0; k <= 4000; ++k) {
      const double t = k / 4000.0;
      const double d = -1.0 + 1e6 * std::pow(t, 6);
      const double y = closed(d);
      for (double f : {1.0, 1.0 + 1e-12, 1.0 - 1e-9, 1.0 + 1e-6, 1.0 - 1e-3, 1.1, 0.8, 2.0, 10.0})
        worst = std::max(worst, std::abs(jkr::contact_radius_root(d, f * y) / y - 1.0));
    }
    CHECK(worst <= 1e-15);
  }
  SECTION("followed step by step, as a contact is: each guess the previous answer, within 1e-15") {
    double worst = 0.0, y = 0.0;
    for (int k = 0; k <= 200000; ++k) {  // load, unload to the break and reload, in 1e-4 δ_C steps near the break
      const double t = k / 200000.0;
      const double d = 50.0 * std::sin(6.0 * t) * std::sin(6.0 * t) - 1.0;
      y = jkr::contact_radius_root(d, y);
      worst = std::max(worst, std::abs(y / closed(d) - 1.0));
    }
    CHECK(worst <= 1e-15);
  }
  SECTION("no usable starting point, or near the branch point: the closed form itself") {
    for (double d : {-1.0, -0.9, -0.7, 0.0, 1.0, 1e3}) {
      const double y = closed(d);
      for (double y0 : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")})
        CHECK(jkr::contact_radius_root(d, y0) == y);
    }
    for (double d : {-1.0, -0.95, -0.8, -0.7}) CHECK(jkr::contact_radius_root(d, closed(d) * 1.001) == closed(d));
    CHECK(std::isnan(jkr::contact_radius_root(std::nan(""), 1.0)));
  }
  SECTION("the force from the root: 4y^6 - 4y^3 = force_ratio(y^2)") {
    for (double y : {0.55, 0.7, 0.9, 1.0, 1.3, 3.0, 30.0})
      CHECK_THAT(jkr::force_ratio_of_root(y), WithinAbs(jkr::force_ratio(y * y), 1e-13 * std::max(1.0, std::pow(y, 6))));
  }
}

TEST_CASE("JKR branch agrees with the load form a^3 = (3R/4E)[F + 3piwR + sqrt(6piwRF + (3piwR)^2)]", "[jkr]") {
  const PairConstants pc = case_a_pair();
  const double P = 3.0 * pi * pc.omega * pc.R;  // = 2 F_C
  for (double d : {-0.3, 0.0, 0.5, 1.2114, 3.0, 10.0, 100.0}) {
    const double x = jkr::contact_radius_ratio(d);
    if (x < jkr_x_min_force) continue;  // the load form is the load-controlled stable part, F >= -F_C
    const double F = pc.F_C * jkr::force_ratio(x);
    const double a3 = 3.0 * pc.R / (4.0 * pc.E) * (F + P + std::sqrt(6.0 * pi * pc.omega * pc.R * F + P * P));
    CHECK_THAT(std::pow(x * pc.a0, 3), WithinRel(a3, 1e-9));
  }
}

TEST_CASE("JKR reduces to Hertz as w -> 0", "[jkr][hertz]") {
  Material m;
  m.work_of_adhesion = 1e-12;
  const Sphere s{1e-6, 2500.0};
  const PairConstants pc = make_pair(m, s, s);
  for (double delta : {1e-9, 1e-8, 5e-8}) {
    const NormalResult r = JkrNormal{}(pc, delta, true);
    CHECK_THAT(r.F_ne, WithinRel(hertz::force(pc.R, pc.E, delta), 1e-4));
    CHECK_THAT(r.a, WithinRel(hertz::contact_radius(pc.R, delta), 1e-4));
  }
}

TEST_CASE("JKR force is the derivative of the stored energy: F = dU/ddelta = -dU/dr", "[jkr]") {
  const PairConstants pc = case_a_pair();
  for (double d : {-0.9, -0.5, 0.0, 0.7, 1.2114, 2.0, 5.0, 20.0}) {
    const double delta = d * pc.delta_C, h = 1e-5 * pc.delta_C;
    const double dU = (JkrNormal::energy(pc, delta + h) - JkrNormal::energy(pc, delta - h)) / (2.0 * h);
    const double F = JkrNormal{}(pc, delta, true).F_ne;
    CHECK_THAT(dU, WithinAbs(F, 1e-7 * pc.F_C));
  }
}

TEST_CASE("JKR hysteresis energy equals the work of the attractive force from 0 to -delta_C", "[jkr]") {
  // Simpson quadrature of -∫_{-1}^{0} (F/F_C) d(δ/δ_C), in x to avoid the singular da/dδ.
  const int n = 2000;
  const double x0 = jkr_x_break, x1 = jkr_x_snap, hx = (x1 - x0) / n;
  auto integrand = [](double x) {
    return jkr::force_ratio(x) * std::cbrt(6.0) * (4.0 * x - 2.0 / 3.0 / std::sqrt(x));
  };
  double sum = integrand(x0) + integrand(x1);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(x0 + k * hx);
  const double W = -sum * hx / 3.0;
  CHECK(W > 0.0);
  CHECK_THAT(jkr::hysteresis_energy_ratio(), WithinRel(W, 1e-10));
}

TEST_CASE("JKR load -> contact radius: inverse of F/F_C = 4x^3 - 4x^(3/2) on the stable branch", "[jkr]") {
  SECTION("landmarks: pull-off, snap-in load, zero load") {
    CHECK_THAT(jkr::contact_radius_ratio_from_load(-1.0), WithinRel(jkr_x_min_force, 1e-15));
    CHECK_THAT(jkr::contact_radius_ratio_from_load(-8.0 / 9.0), WithinRel(jkr_x_snap, 1e-14));
    CHECK_THAT(jkr::contact_radius_ratio_from_load(0.0), WithinRel(1.0, 1e-15));
    CHECK(jkr::contact_radius_ratio_from_load(-2.0) == jkr_x_min_force);  // no equilibrium below -F_C
  }
  SECTION("round trip through force_ratio, and a grows with the load") {
    double worst = 0.0, prev = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double f = -1.0 + 1e-3 * k * k;  // -F_C ... ~4000 F_C
      const double x = jkr::contact_radius_ratio_from_load(f);
      CHECK(x >= jkr_x_min_force);
      CHECK(x > prev);
      prev = x;
      worst = std::fmax(worst, std::abs(jkr::force_ratio(x) - f) / std::fmax(1.0, std::abs(f)));
    }
    CHECK(worst <= 1e-13);
  }
  SECTION("agrees with the displacement-controlled branch where both exist (x >= 2^(-2/3))") {
    for (double d : {-0.6, 0.0, 1.2114, 5.0, 50.0}) {
      const double x = jkr::contact_radius_ratio(d);
      if (x < jkr_x_min_force) continue;
      CHECK_THAT(jkr::contact_radius_ratio_from_load(jkr::force_ratio(x)), WithinRel(x, 1e-12));
    }
  }
  SECTION("the paper's load form a^3 = (3R/4E)[F + 3piwR + sqrt(6piwRF + (3piwR)^2)]") {
    const PairConstants pc = case_a_pair();
    const double P = 3.0 * pi * pc.omega * pc.R;
    for (double F_over_FC : {-1.0, -0.5, 0.0, 0.3, 1.0, 10.0, 1000.0}) {
      const double F = F_over_FC * pc.F_C;
      const double a3 = 3.0 * pc.R / (4.0 * pc.E) * (F + P + std::sqrt(6.0 * pi * pc.omega * pc.R * F + P * P));
      CHECK_THAT(std::pow(jkr::contact_radius_ratio_from_load(F_over_FC) * pc.a0, 3), WithinRel(a3, 1e-12));
    }
  }
}
