// The NLopt equilibrium solver against the closed forms, and where there are none against the independent
// bracketing reference (issue acceptance 1: agreement to 1e-6 relative along every line, over a grid of θ).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "dem/common/error.hpp"
#include "dem/io/h5.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/sliding.hpp"
#include "equilibrium/diagram.hpp"
#include "equilibrium/solver.hpp"

using namespace adem::equilibrium;
using adem::contact::pi;
using Catch::Matchers::WithinRel;

namespace {
constexpr double deg = pi / 180.0;
constexpr double tolerance = 1e-6;

adem::twobody::PairSetup spheres(double r1, double r2) {
  adem::twobody::PairSetup s;
  s.sphere_i.radius = r1;
  s.sphere_j.radius = r2;
  return s;
}

Problem only(Problem p, Limit l) {
  p.sliding = l == Limit::sliding;
  p.rolling = l == Limit::rolling;
  return p;
}

// min over the active limits of the closed forms at ψ = θ + β (lever r_1).
double closed_form(const Problem& p, double theta) {
  const double psi = theta + p.direction, c = p.pc.xi_crit / p.r1;
  double F = pull_off_line_force(p.pc.F_C, psi);
  if (p.sliding) F = std::min(F, sliding_line_force(p.pc.friction, p.pc.F_C, psi));
  if (p.rolling) F = std::min(F, rolling_line_force(p.pc.F_C, c, psi));
  return F;
}

struct Agreement {
  double worst = 0.0;
  int compared = 0, unlimited = 0, fallbacks = 0, mismatched_unlimited = 0;
};

// θ from 0 to 90° in steps of 0.25°; `reference` = closed forms or the bracketing search.
Agreement compare(const Problem& p, bool closed) {
  Agreement a;
  for (int k = 0; k <= 360; ++k) {
    const double theta = 0.25 * k * deg;
    const Solution s = max_force(p, theta);
    a.fallbacks += s.fallback_used;
    const double ref = closed ? closed_form(p, theta) : max_force_bracket(p, theta).force;
    const bool ref_unlimited = !(ref < 1e8 * p.pc.F_C);
    if (s.unlimited || ref_unlimited) {
      a.unlimited += s.unlimited;
      a.mismatched_unlimited += s.unlimited != ref_unlimited;
      continue;
    }
    ++a.compared;
    a.worst = std::max(a.worst, std::abs(s.force / ref - 1.0));
  }
  return a;
}

void require_agreement(const Agreement& a, const std::string& what) {
  INFO(what << ": worst relative difference " << a.worst << " over " << a.compared << " angles, " << a.unlimited
            << " unlimited, " << a.fallbacks << " fallbacks");
  CHECK(a.compared > 100);
  CHECK(a.worst <= tolerance);
  CHECK(a.mismatched_unlimited == 0);
  CHECK(a.fallbacks == 0);
}
}  // namespace

TEST_CASE("NLopt solver = closed forms along the sliding, rolling and combined lines", "[solver]") {
  for (double r : {1e-6, 10e-6, 50e-6}) {
    const Problem p = make_problem(spheres(r, r));
    require_agreement(compare(only(p, Limit::sliding), true), "sliding r = " + radius_tag(r));
    require_agreement(compare(only(p, Limit::rolling), true), "rolling r = " + radius_tag(r));
    require_agreement(compare(p, true), "sliding + rolling r = " + radius_tag(r));
  }
}

TEST_CASE("NLopt solver: a tilted force, unequal radii and a sphere on a plane", "[solver]") {
  SECTION("F_ext at beta from the vertical, including pulls away from the contact (pull-off limit)") {
    for (double beta : {-30.0, 30.0, 60.0, 85.0}) {
      const Problem p = make_problem(spheres(10e-6, 10e-6), beta * deg);
      require_agreement(compare(p, true), "beta = " + std::to_string(beta));
      require_agreement(compare(only(p, Limit::sliding), true), "sliding, beta = " + std::to_string(beta));
    }
    // A pull at ψ = 150°: the pull-off load F_C/|cos ψ| binds before sliding and rolling when they are off.
    Problem q = only(make_problem(spheres(10e-6, 10e-6), 60 * deg), Limit::none);
    const Solution s = max_force(q, 90 * deg);
    CHECK(s.binding == Limit::pull_off);
    CHECK_THAT(s.force, WithinRel(q.pc.F_C / std::cos(30 * deg), tolerance));
  }
  SECTION("unequal spheres: R = r1 r2/(r1 + r2), xi_crit = theta_crit R, lever r_1") {
    for (auto [r1, r2] : {std::pair{10e-6, 1e-6}, std::pair{1e-6, 10e-6}, std::pair{50e-6, 10e-6}}) {
      const Problem p = make_problem(spheres(r1, r2));
      CHECK_THAT(p.pc.R, WithinRel(r1 * r2 / (r1 + r2), 1e-14));
      require_agreement(compare(p, true), "r1 = " + radius_tag(r1) + ", r2 = " + radius_tag(r2));
    }
  }
  SECTION("sphere on a plane: R = r_p") {
    adem::twobody::PairSetup s = spheres(10e-6, 10e-6);
    s.plane = true;
    const Problem p = make_problem(s);
    CHECK(p.pc.R == 10e-6);
    require_agreement(compare(p, true), "plane");
    require_agreement(compare(only(p, Limit::rolling), true), "plane, rolling");
  }
}

TEST_CASE("NLopt solver where no closed form exists: the DEM's lever r_1 - delta/2, the pressure view", "[solver]") {
  for (double r : {1e-6, 50e-6}) {
    const Problem cp = make_problem(spheres(r, r), 0.0, Lever::contact_point);
    require_agreement(compare(cp, false), "contact-point lever, r = " + radius_tag(r));
    require_agreement(compare(only(cp, Limit::rolling), false), "contact-point lever, rolling, r = " + radius_tag(r));
    const Problem pv = make_problem(spheres(r, r), 0.0, Lever::radius, RollingModel::pressure);
    require_agreement(compare(only(pv, Limit::rolling), false), "pressure view, r = " + radius_tag(r));
    // The smaller lever makes rolling harder: the DEM line lies above the paper's r_p-lever line.
    const double theta = 30 * deg;
    CHECK(max_force(only(cp, Limit::rolling), theta).force >
          max_force(only(make_problem(spheres(r, r)), Limit::rolling), theta).force);
  }
  SECTION("pressure view against its explicit parametrisation by the contact radius") {
    // With x = a/a0 ≥ 1: N = F_C(4x³ - 4x^(3/2)), T = a(N + 2F_C)/r_1, F = |(N, T)|, θ = atan2(T, N); on the
    // part where θ falls with x this is the first limit met by a growing load at that θ.
    const Problem pv = only(make_problem(spheres(10e-6, 10e-6), 0.0, Lever::radius, RollingModel::pressure),
                            Limit::rolling);
    const double F_C = pv.pc.F_C;
    auto point = [&](double x) {
      const double N = F_C * adem::contact::jkr::force_ratio(x);
      const double T = pv.pc.a0 * x * (N + 2.0 * F_C) / pv.r1;
      return std::pair{std::hypot(N, T), std::atan2(T, N)};
    };
    int checked = 0;
    for (double x = 1.0 + 1e-6; x < 20.0; x *= 1.01) {
      const auto [F, theta] = point(x);
      if (point(x * 1.001).second >= theta) break;  // past the minimum angle of the line
      CHECK_THAT(max_force(pv, theta).force, WithinRel(F, tolerance));
      ++checked;
    }
    CHECK(checked > 10);
  }
}

TEST_CASE("NLopt solver: unlimited loads, the diagnostics and bad input", "[solver]") {
  const Problem p = make_problem(spheres(1e-6, 1e-6));
  SECTION("below tan(theta) = mu sliding alone never limits") {
    const Solution s = max_force(only(p, Limit::sliding), 10 * deg);
    CHECK(s.unlimited);
    CHECK(std::isinf(s.force));
  }
  SECTION("the answer is on the line and the balance holds") {
    const Solution s = max_force(p, 45 * deg);
    CHECK(s.method == "nlopt-slsqp");
    CHECK_FALSE(s.fallback_used);
    CHECK(s.binding == Limit::rolling);
    CHECK(std::abs(s.boundary_violation) < 1e-8);
    CHECK(s.residual < 1e-9);
    CHECK(s.evaluations > 0);
    CHECK_THAT(s.at_limit.M, WithinRel(rolling_capacity(p, s.at_limit.N), 1e-9));
  }
  SECTION("Hertz has no maximal load; angles out of range") {
    adem::twobody::PairSetup h = spheres(1e-6, 1e-6);
    h.model = adem::contact::NormalModel::hertz;
    CHECK_THROWS_AS(max_force(make_problem(h), 10 * deg), adem::InputError);
    CHECK_THROWS_AS(max_force(p, -0.1), adem::InputError);
    CHECK_THROWS_AS(max_force(p, 2.0), adem::InputError);
  }
}

TEST_CASE("diagram: lines, region and the NLopt cross-check table", "[solver][diagram]") {
  DiagramOptions o;
  o.points = 61;
  o.angles = 46;
  const Diagram d = compute_diagram(o);
  REQUIRE(d.lines.size() == 3);
  CHECK(d.max_rel_disagreement <= tolerance);
  for (const RadiusLines& rl : d.lines) {
    CHECK(rl.nlopt_fallbacks == 0);
    for (std::size_t k = 0; k < d.force_axis.size(); ++k) {
      CHECK(rl.theta_rolling[k] <= rl.theta_sliding[k]);                         // rolling breaks first
      CHECK(rl.theta_region[k] == std::min(rl.theta_sliding[k], rl.theta_rolling[k]));
      CHECK(rl.theta_hertz[k] <= std::atan(0.3) / deg + 1e-9);                   // Hertz sliding cap
    }
  }
  // Default axis F/F_C, 1e-3 ... 1e3: light loads hold up to 90°, heavy ones only near 0°.
  CHECK(d.lines[0].theta_sliding.front() == 90.0);
  CHECK(d.lines[0].theta_rolling.back() < 0.1);
  {  // the summary: the table's θ = 90° row in F_C, the steepest Hertz angle (below the μ_f = 0.3 cap, above 0)
    REQUIRE(d.angles_deg.back() == 90.0);
    const RadiusLines& rl = d.lines[1];
    const LineSummary ls = summarize(rl);
    CHECK(ls.sliding_at_90_over_fc == rl.force_sliding.back() / rl.F_C);
    CHECK(ls.rolling_at_90_over_fc == rl.force_rolling.back() / rl.F_C);
    CHECK(ls.rolling_at_90_over_fc < ls.sliding_at_90_over_fc);  // rolling breaks first, also at 90°
    CHECK(ls.pressure_at_90_over_fc == rl.force_pressure.back() / rl.F_C);
    CHECK(ls.hertz_max_angle_deg == *std::max_element(rl.theta_hertz.begin(), rl.theta_hertz.end()));
    CHECK(ls.hertz_max_angle_deg > 0.0);
    CHECK(ls.hertz_max_angle_deg <= std::atan(0.3) / deg + 1e-9);
  }
  {  // files: the HDF5 data read back
    const auto dir = std::filesystem::temp_directory_path() / "adem_test_equilibrium_diagram";
    std::filesystem::remove_all(dir);
    write_h5(d, o, dir / "eq.h5", {{"version", "test"}});
    write_lines_csv(d, dir / "lines.csv");
    const adem::io::H5Reader r(dir / "eq.h5");
    CHECK(r.attribute_string("/", "axis") == "fc");
    CHECK(r.attribute_string("/", "version") == "test");
    CHECK(r.read_doubles("/force_over_fc") == d.force_axis);
    CHECK(r.read_doubles("/radius_2/theta_rolling_deg") == d.lines[2].theta_rolling);
    CHECK(r.attribute_double("/radius_2", "radius") == 50e-6);
    CHECK(std::filesystem::file_size(dir / "lines.csv") > 1000);
    std::filesystem::remove_all(dir);
  }
  {  // bad options
    DiagramOptions bad;
    bad.radii = {1e-6, -1.0};
    CHECK_THROWS_AS(compute_diagram(bad), adem::InputError);
    bad = DiagramOptions{};
    bad.setup.material.work_of_adhesion = 0.0;
    CHECK_THROWS_AS(compute_diagram(bad), adem::InputError);
    bad = DiagramOptions{};
    bad.force_min = 10.0;
    CHECK_THROWS_AS(compute_diagram(bad), adem::InputError);
  }
}

TEST_CASE("compliant geometry: the line of centres turned by the springs", "[solver][compliant]") {
  const adem::twobody::PairSetup s = spheres(1e-6, 1e-6);
  Problem p = only(make_problem(s, 0.0, Lever::contact_point), Limit::rolling);
  p.compliant = true;
  SECTION("at the rolling limit the rolling spring turns it by theta_crit*l/d (plus the sliding spring's share)") {
    const double theta = 10 * deg;
    const Solution sol = max_force(p, theta);
    const Loads& l = sol.at_limit;
    const double d = 2.0 * s.sphere_i.radius - overlap(p, l.N);
    const double k_T = adem::contact::sliding::stiffness(p.pc.G, l.a);
    CHECK_THAT(l.psi - theta, WithinRel(l.l * 0.01 / d + l.T / (k_T * d), 1e-9));
    CHECK_THAT(l.psi - theta, WithinRel(0.005, 0.05));  // ≈ θ_crit/2 for equal spheres
  }
  SECTION("NLopt agrees with the bracketing reference; the compliant line lies below the rigid one") {
    require_agreement(compare(p, false), "compliant rolling, contact-point lever");
    Problem rigid = p;
    rigid.compliant = false;
    for (double t : {0.5, 2.0, 10.0, 45.0}) {
      const double fc = max_force(p, t * deg).force, fr = max_force(rigid, t * deg).force;
      CHECK(fc < fr);
      if (t == 0.5) CHECK(fc < 0.6 * fr);   // small angles: a large correction
      if (t == 45.0) CHECK(fc > 0.99 * fr);
    }
  }
  SECTION("on a plane the normal does not turn: compliant = rigid") {
    adem::twobody::PairSetup sp = s;
    sp.plane = true;
    Problem q = make_problem(sp);
    Problem qc = q;
    qc.compliant = true;
    CHECK_THAT(max_force(qc, 10 * deg).force, WithinRel(max_force(q, 10 * deg).force, 1e-9));
  }
}

// Not part of the suite (hidden): prints the agreement table quoted in docs/equilibrium.md.
//   build/tests/equilibrium/test_equilibrium "[report]"
TEST_CASE("report: NLopt vs closed forms and the bracketing reference", "[.][report]") {
  auto row = [](const std::string& what, const Problem& p, bool closed) {
    const Agreement a = compare(p, closed);
    std::printf("| %-44s | %-9s | %8.1e | %4d | %4d | %3d |\n", what.c_str(), closed ? "closed" : "bracket", a.worst,
                a.compared, a.unlimited, a.fallbacks);
  };
  std::printf("| case | reference | max rel. diff | finite angles | unlimited | fallbacks |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double r : {1e-6, 10e-6, 50e-6}) {
    const Problem p = make_problem(spheres(r, r));
    row("sliding, r_p = " + radius_tag(r), only(p, Limit::sliding), true);
    row("rolling (k_r xi_crit), r_p = " + radius_tag(r), only(p, Limit::rolling), true);
    row("sliding + rolling, r_p = " + radius_tag(r), p, true);
  }
  for (double beta : {-30.0, 30.0, 60.0, 85.0})
    row("tilted force beta = " + std::to_string(static_cast<int>(beta)) + " deg, 10um",
        make_problem(spheres(10e-6, 10e-6), beta * deg), true);
  row("10um on 1um", make_problem(spheres(10e-6, 1e-6)), true);
  row("1um on 10um", make_problem(spheres(1e-6, 10e-6)), true);
  row("50um on 10um", make_problem(spheres(50e-6, 10e-6)), true);
  adem::twobody::PairSetup pl = spheres(10e-6, 10e-6);
  pl.plane = true;
  row("10um on a plane", make_problem(pl), true);
  for (double r : {1e-6, 50e-6}) {
    row("contact-point lever, r_p = " + radius_tag(r), make_problem(spheres(r, r), 0.0, Lever::contact_point), false);
    row("pressure view (rolling), r_p = " + radius_tag(r),
        only(make_problem(spheres(r, r), 0.0, Lever::radius, RollingModel::pressure), Limit::rolling), false);
    Problem c = only(make_problem(spheres(r, r), 0.0, Lever::contact_point), Limit::rolling);
    c.compliant = true;
    row("compliant rolling, contact-point, r_p = " + radius_tag(r), c, false);
  }
}

// adem equilibrium point's assessment: the largest load at θ is the smaller of what each limit alone allows, the
// limit that binds is that one, and the margins at a load below it hold; without adhesion there is no largest load.
TEST_CASE("a point's assessment: the largest load is the binding limit's, per limit alone", "[solver][point]") {
  const Problem p = make_problem(spheres(10e-6, 10e-6), 0.0, Lever::radius, RollingModel::dem);
  for (double theta_deg : {5.0, 30.0, 60.0}) {
    CAPTURE(theta_deg);
    const double theta = theta_deg * deg;
    const PointAssessment a = assess_point(p, theta, 0.0);
    REQUIRE(std::isfinite(a.max_force));
    const double smaller = std::min(a.max_force_sliding, a.max_force_rolling);
    CHECK_THAT(a.max_force, WithinRel(smaller, tolerance));
    CHECK(a.binding == (a.max_force_rolling < a.max_force_sliding ? Limit::rolling : Limit::sliding));
    CHECK(assess_point(p, theta, 0.5 * a.max_force).margins.holds);
    CHECK_FALSE(assess_point(p, theta, 1.5 * a.max_force).margins.holds);
  }
  adem::twobody::PairSetup hertz = spheres(10e-6, 10e-6);
  hertz.model = adem::contact::NormalModel::hertz;
  const PointAssessment h = assess_point(make_problem(hertz, 0.0, Lever::radius, RollingModel::dem), 10.0 * deg, 1e-9);
  CHECK(std::isnan(h.max_force));
  CHECK(h.binding == Limit::none);
}
