#include "validation/cases.hpp"

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "analysis/forces.hpp"
#include "analysis/paper.hpp"
#include "dem/contact/hertz.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/twobody/experiments.hpp"
#include "equilibrium/balance.hpp"
#include "equilibrium/dynamics.hpp"
#include "equilibrium/solver.hpp"
#include "validation/packing_cases.hpp"
#include "workflow/costs.hpp"

namespace adem::validation {

namespace {

Check make(std::string q, double e, double m, double tol, std::string kind, std::string reason, bool pass) {
  Check c;
  c.quantity = std::move(q);
  c.expected = e;
  c.measured = m;
  c.tolerance = tol;
  c.kind = std::move(kind);
  c.reason = std::move(reason);
  c.pass = pass;
  return c;
}

}  // namespace

const char* to_string(Status s) {
  switch (s) {
    case Status::agrees: return "agrees";
    case Status::fails: return "fails";
    case Status::differs: return "known difference";
    case Status::regressed: return "regressed";
    case Status::unexpected: return "agrees (known difference gone)";
  }
  return "?";
}

Status Check::status() const {
  if (!known) return pass ? Status::agrees : Status::fails;
  if (pass) return Status::unexpected;
  return std::isfinite(measured) && std::abs(measured - reference) <= reference_tolerance ? Status::differs
                                                                                           : Status::regressed;
}

Check relative(std::string q, double e, double m, double tol, std::string reason) {
  return make(std::move(q), e, m, tol, "rel", std::move(reason), std::isfinite(m) && std::abs(m / e - 1.0) <= tol);
}
Check absolute(std::string q, double e, double m, double tol, std::string reason) {
  return make(std::move(q), e, m, tol, "abs", std::move(reason), std::isfinite(m) && std::abs(m - e) <= tol);
}
Check boolean(std::string q, bool e, bool m, std::string reason) {
  return make(std::move(q), e ? 1.0 : 0.0, m ? 1.0 : 0.0, 0.0, "bool", std::move(reason), e == m);
}

namespace {

using twobody::PairSetup;

std::vector<Check> jkr_relations(bool) {
  namespace j = contact::jkr;
  const std::string exact = "closed form, round-off only";
  std::vector<Check> c;
  c.push_back(relative("F/F_C at snap-in (delta = 0)", -8.0 / 9.0, j::force_ratio(j::contact_radius_ratio(0.0)), 1e-12, exact));
  c.push_back(relative("F/F_C minimum", -1.0, j::force_ratio(contact::jkr_x_min_force), 1e-12, exact));
  c.push_back(relative("F/F_C at break (delta = -delta_C)", -5.0 / 9.0, j::force_ratio(contact::jkr_x_break), 1e-12, exact));
  c.push_back(relative("delta/delta_C at F = 0", 2.0 / 3.0 * std::cbrt(6.0), j::overlap_ratio(1.0), 1e-12, exact));
  double worst = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double d = -1.0 + 101.0 * std::pow(k / 4000.0, 3);
    worst = std::max(worst, std::abs(j::overlap_ratio(j::contact_radius_ratio(d)) - d) / std::max(1.0, std::abs(d)));
  }
  c.push_back(absolute("worst delta -> a -> delta round trip, -delta_C..100 delta_C", 0.0, worst, 1e-12, exact));
  PairSetup s;
  s.material.work_of_adhesion = 1e-12;
  const auto pc = twobody::pair_constants(s);
  const double delta = 1e-8;
  const double x = j::contact_radius_ratio(delta / pc.delta_C);
  c.push_back(relative("JKR force at w -> 0 / Hertz force", 1.0,
                       pc.F_C * j::force_ratio(x) / contact::hertz::force(pc.R, pc.E, delta), 1e-4,
                       "adhesive correction O(sqrt(w/(E delta))) at w = 1e-12 J/m^2"));
  return c;
}

std::vector<Check> pulloff(bool quick) {
  std::vector<Check> c;
  for (bool plane : {false, true}) {
    PairSetup s;
    s.plane = plane;
    const auto r = twobody::pulloff(s, 0.0, 2.0, quick ? 1e-3 : 1e-4);
    const std::string who = plane ? " (sphere-plane)" : " (sphere-sphere)";
    c.push_back(relative("peak tension / F_C" + who, 1.0, r.peak_tension_over_fc, 0.005,
                         "issue acceptance; sampling of the flat minimum and the 1e-4 F_C dashpot share"));
    c.push_back(relative("overlap at break / delta_C" + who, -1.0, r.break_overlap_over_delta_c, 0.01,
                         "issue acceptance; one overlap increment (1e-3 or 1e-4 delta_C)"));
  }
  return c;
}

std::vector<Check> collisions(bool quick) {
  std::vector<Check> c;
  const std::vector<double> speeds = quick ? std::vector<double>{0.1, 10.0} : std::vector<double>{0.1, 0.3, 1, 3, 10};
  for (double e : {0.3, 0.5, 0.9})
    for (double v : speeds)
      for (bool plane : {false, true}) {
        PairSetup s;
        s.material.work_of_adhesion = 0.0;
        s.material.restitution = e;
        s.plane = plane;
        char q[96];
        std::snprintf(q, sizeof q, "restitution, e = %.1f, %g m/s, %s", e, v, plane ? "plane" : "spheres");
        c.push_back(relative(q, e, twobody::collide(s, v).restitution, 0.02,
                             "docs/physics.md: Marshall's alpha(e) fit with m = 2m*"));
      }
  PairSetup s;
  s.material.work_of_adhesion = 0.0;
  s.material.restitution = 1.0;
  s.time_step_fraction = 0.005;
  c.push_back(absolute("kinetic energy after/before, e = 1, w = 0, 1 m/s", 1.0, twobody::collide(s, 1.0).energy_ratio,
                       1e-6, "velocity Verlet at dt = T/200 on the non-smooth Hertz onset"));
  for (bool plane : {false, true}) {
    PairSetup u;
    u.material.restitution = 1.0;
    u.plane = plane;
    u.time_step_fraction = 0.005;
    const double theory = twobody::undamped_sticking_speed(twobody::pair_constants(u));
    double lo = 0.5 * theory, hi = 2.0 * theory;
    while (hi - lo > 2e-3 * theory) {
      const double mid = 0.5 * (lo + hi);
      (twobody::collide(u, mid).stuck ? lo : hi) = mid;
    }
    c.push_back(relative(std::string("undamped sticking speed / sqrt(2W/m*), ") + (plane ? "plane" : "spheres"), 1.0,
                         0.5 * (lo + hi) / theory, 0.01, "issue acceptance; bisection to 0.2 %"));
  }
  return c;
}

std::vector<Check> thresholds(bool) {
  std::vector<Check> c;
  const PairSetup s;
  for (auto mode : {twobody::ThresholdMode::sliding, twobody::ThresholdMode::rolling, twobody::ThresholdMode::twisting}) {
    const auto below = twobody::threshold(s, mode, 0.9), above = twobody::threshold(s, mode, 1.1);
    c.push_back(boolean(below.mode + " holds at 0.9 x limit", true, below.held, "slow ramp, no overshoot"));
    c.push_back(boolean(above.mode + " slips at 1.1 x limit", false, above.held, "slow ramp, no overshoot"));
  }
  return c;
}

std::vector<Check> equilibrium_closed_forms(bool quick) {
  namespace eq = equilibrium;
  std::vector<Check> c;
  const double deg = std::acos(-1.0) / 180.0;
  for (double r : quick ? std::vector<double>{1e-6} : std::vector<double>{1e-6, 10e-6, 50e-6}) {
    PairSetup s;
    s.sphere_i.radius = s.sphere_j.radius = r;
    eq::Problem p = eq::make_problem(s);
    double worst = 0.0;
    for (double t = 5.0; t <= 90.0; t += quick ? 17.0 : 5.0) {
      for (bool sliding : {true, false}) {
        eq::Problem q = p;
        q.sliding = sliding;
        q.rolling = !sliding;
        const double theta = t * deg;
        const double closed = sliding ? eq::sliding_line_force(p.pc.friction, p.pc.F_C, theta)
                                      : eq::rolling_line_force(p.pc.F_C, p.pc.xi_crit / p.r1, theta);
        const double solved = eq::max_force(q, theta).force;
        if (std::isfinite(closed) && std::isfinite(solved)) worst = std::max(worst, std::abs(solved / closed - 1.0));
      }
    }
    char q[80];
    std::snprintf(q, sizeof q, "worst |NLopt / closed form - 1|, r_p = %g um", r * 1e6);
    c.push_back(absolute(q, 0.0, worst, 1e-6, "issue acceptance (solver tolerance 1e-12)"));
  }
  return c;
}

std::vector<Check> equilibrium_dem(bool quick) {
  namespace eq = equilibrium;
  std::vector<Check> c;
  const PairSetup s;
  for (auto m : {eq::Mechanism::sliding, eq::Mechanism::rolling}) {
    const auto pts = eq::verify_line(s, m, eq::verification_angles(s, m, quick ? 3 : 20));
    int agree = 0;
    for (const auto& p : pts) agree += p.agrees() ? 1 : 0;
    c.push_back(absolute(std::string(eq::to_string(m)) + " line: DEM runs disagreeing with the solver (of " +
                             std::to_string(pts.size()) + ", 10 % inside/outside)",
                         0.0, static_cast<double>(pts.size()) - agree, 0.0, "every point must agree"));
  }
  return c;
}

std::vector<Check> statistics(bool quick) {
  // f drawn from a density ∝ f^θ e^(-βf) (a gamma distribution with shape θ + 1 and rate β), at the paper's normal
  // exponents.
  std::vector<Check> c;
  const double theta = analysis::paper::theta_normal, beta = analysis::paper::beta_normal;
  std::mt19937_64 rng(2024);
  std::gamma_distribution<double> g(theta + 1.0, 1.0 / beta);
  std::vector<double> f(quick ? 100000 : 400000);
  double mean = 0.0;
  for (double& x : f) mean += (x = g(rng));
  mean /= static_cast<double>(f.size());
  for (double& x : f) x /= mean;  // fit_tails works in units of the mean; θ is scale-free, β scales with it
  const auto fits = analysis::fit_tails(f);
  c.push_back(relative("power-law exponent theta (small f)", theta, fits.small.theta, 0.05, "issue acceptance, 1e5 samples"));
  c.push_back(relative("exponential rate beta (large f)", beta, fits.large.rate / mean, 0.05, "issue acceptance, 1e5 samples"));
  return c;
}

// A case without depositions, as the table's run.
std::function<std::vector<Check>(bool, const Deposited&)> no_depositions(std::vector<Check> (*run)(bool)) {
  return [run](bool quick, const Deposited&) { return run(quick); };
}

}  // namespace

std::vector<scene::SceneConfig> distinct_scenes(const std::vector<scene::SceneConfig>& scenes) {
  std::vector<scene::SceneConfig> out;
  std::set<std::string> seen;
  for (const auto& cfg : scenes)
    if (seen.insert(workflow::case_key(cfg)).second) out.push_back(cfg);
  return out;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"jkr-relations", "JKR analytic points, a(delta) round trip, Hertz limit", true, no_depositions(jkr_relations)},
      {"pulloff", "displacement-controlled pull-off in the two-body DEM", true, no_depositions(pulloff)},
      {"collisions", "restitution vs speed, energy conservation, undamped sticking speed", true,
       no_depositions(collisions)},
      {"thresholds", "sliding, rolling, twisting limits in controlled two-particle tests", true,
       no_depositions(thresholds)},
      {"equilibrium-closed-forms", "NLopt equilibrium solver vs the closed-form lines", true,
       no_depositions(equilibrium_closed_forms)},
      {"equilibrium-dem", "two-particle DEM on both sides of the sliding and rolling lines", true,
       no_depositions(equilibrium_dem)},
      {"regimes", "depositions at Ad = 100, 4.8, 0.1, 1e-3 land in the paper's regime ranges", false, regimes,
       regimes_scenes, Kind::comparison},
      {"equal-ad", "Ad = 4.8 from three (r_p, U0, w): equal phi within the seed spread", false, equal_ad,
       equal_ad_scenes, Kind::comparison},
      {"equal-ad-elastic", "Ad = 4.8 and w/(E R) = 6e-5 from three (r_p, U0, w, E): equal phi within the seed spread",
       false, equal_ad_elastic, equal_ad_elastic_scenes},
      {"equal-ad-similar",
       "Ad = 0.96 at r_p 10 and 50 um with w/(E R), the weight number and gH/U0^2 equal: equal phi within the seed spread",
       false, equal_ad_similar, equal_ad_similar_scenes},
      {"paper-tables", "Table 1 (L-sensitivity) and Table 3 (cases a-g) against the paper", false, paper_tables,
       paper_tables_scenes, Kind::comparison},
      {"statistics", "force-tail fits recover theta, beta of a synthetic f^theta e^(-beta f)", true,
       no_depositions(statistics)},
  };
  return all;
}

}  // namespace adem::validation
