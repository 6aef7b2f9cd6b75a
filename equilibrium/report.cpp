#include "equilibrium/report.hpp"

#include <cmath>
#include <sstream>

#include "dem/common/format.hpp"
#include "dem/twobody/report.hpp"

namespace adem::equilibrium {

namespace {

using common::printf_string;
using nlohmann::json;
constexpr double deg = contact::pi / 180.0;

// JSON has no infinity or NaN: a limit that does not exist (no line at 90°, unlimited load) is null.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string micron(double r) {
  std::ostringstream s;
  s << r * 1e6 << " µm";
  return s.str();
}

// A margin 1 - demand/capacity as a percentage; -inf is a loaded zero capacity, +inf a limit that is off.
std::string percent(double v) {
  if (!std::isfinite(v)) return v < 0 ? "-inf (no capacity)" : "(off)";
  return printf_string("%.2f %%", 100.0 * v);
}

json by_mechanism(const VerificationReport& r) {
  json summary = json::object();  // keyed by mechanism name
  for (auto mech : r.mechanisms) {
    const VerificationTally t = tally(r.points, mech);
    json sm = {{"points", t.points}, {"held", t.held}, {"agree", t.agree}};
    if (t.flagged_failures > 0) {
      sm["onset_min"] = t.onset_min;
      sm["onset_max"] = t.onset_max;
    }
    summary[to_string(mech)] = sm;
  }
  return summary;
}

}  // namespace

json diagram_json(const Diagram& d, const DiagramOptions& o, double compute_time_s, double wall_time_s) {
  json j;
  j["setup"] = twobody::to_json(o.setup);
  j["radii"] = o.radii;
  j["axis"] = to_string(d.axis);
  j["lever"] = to_string(d.lever);
  j["compute_time_s"] = compute_time_s;
  j["wall_time_s"] = wall_time_s;
  j["max_rel_disagreement_nlopt_vs_closed_forms"] = d.max_rel_disagreement;
  for (const auto& rl : d.lines) {
    const LineSummary ls = summarize(rl);
    json r;
    r["radius"] = rl.radius;
    r["critical_force"] = rl.F_C;
    r["weight"] = rl.weight;
    r["sliding_force_at_90deg_over_fc"] = finite_or_null(ls.sliding_at_90_over_fc);
    r["rolling_force_at_90deg_over_fc"] = finite_or_null(ls.rolling_at_90_over_fc);
    r["pressure_force_at_90deg_over_fc"] = finite_or_null(ls.pressure_at_90_over_fc);
    r["hertz_max_angle_deg"] = ls.hertz_max_angle_deg;
    r["max_rel_disagreement_nlopt"] = rl.max_rel_disagreement;
    r["nlopt_fallbacks"] = rl.nlopt_fallbacks;
    j["lines"].push_back(r);
  }
  return j;
}

std::string diagram_text(const Diagram& d, const DiagramOptions& o, double compute_time_s, double wall_time_s) {
  std::string t =
      printf_string("equilibrium diagram: %zu radii, axis %s, lever %s, %d forces x %d angles, %.3f s (%.3f s with files)\n",
                    d.lines.size(), to_string(d.axis), to_string(d.lever), o.points, o.angles, compute_time_s,
                    wall_time_s);
  for (const auto& rl : d.lines) {
    const LineSummary ls = summarize(rl);
    t += printf_string("  r_p = %-8s F_C = %.4g N, weight = %.4g N | at 90 deg: sliding %.4g F_C, rolling %.4g F_C, "
                       "pressure view %.4g F_C | Hertz line <= %.3g deg | NLopt vs closed forms %.2g\n",
                       micron(rl.radius).c_str(), rl.F_C, rl.weight, ls.sliding_at_90_over_fc, ls.rolling_at_90_over_fc,
                       ls.pressure_at_90_over_fc, ls.hertz_max_angle_deg, rl.max_rel_disagreement);
  }
  return t;
}

json point_json(const twobody::PairSetup& s, const Problem& p, const PointQuery& q, const PointAssessment& a) {
  const Loads& l = a.loads;
  const Margins& m = a.margins;
  json jmax = nullptr, jper = json::object();  // no F_C without adhesion: no largest load in its units
  if (p.adhesive) {
    jmax = finite_or_null(a.max_force);
    jper["sliding"] = finite_or_null(a.max_force_sliding);
    jper["rolling"] = finite_or_null(a.max_force_rolling);
  }
  json j;
  j["setup"] = twobody::to_json(s);
  j["theta_deg"] = q.theta_deg;
  j["force"] = q.force;
  j["direction_deg"] = q.direction_deg;
  j["lever"] = to_string(p.lever);
  j["rolling_model"] = to_string(p.rolling_model);
  j["geometry"] = geometry_name(p.compliant);
  j["loaded_angle_deg"] = (l.psi - p.direction) / deg;
  j["critical_force"] = p.pc.F_C;
  j["normal_force"] = l.N;
  j["tangential_force"] = l.T;
  j["rolling_torque"] = l.M;
  j["contact_radius"] = l.a;
  j["lever_arm"] = l.l;
  j["holds"] = m.holds;
  j["closest_limit"] = to_string(m.closest);
  j["margins"] = {{"sliding", finite_or_null(m.sliding)}, {"rolling", finite_or_null(m.rolling)},
                  {"pull_off", finite_or_null(m.pull_off)}};
  j["demand"] = {{"sliding", m.sliding_demand}, {"rolling", m.rolling_demand}, {"pull_off", m.pull_off_demand}};
  j["capacity"] = {{"sliding", m.sliding_capacity}, {"rolling", m.rolling_capacity}, {"pull_off", m.pull_off_capacity}};
  j["max_force"] = jmax;
  j["max_force_by_limit"] = jper;
  j["binding_limit_at_max_force"] = to_string(a.binding);
  j["load_factor"] = std::isfinite(a.max_force) && q.force > 0.0 ? json(a.max_force / q.force) : json(nullptr);
  return j;
}

std::string point_text(const twobody::PairSetup& s, const Problem& p, const PointQuery& q, const PointAssessment& a) {
  const Loads& l = a.loads;
  const Margins& m = a.margins;
  std::string t = printf_string("theta = %g deg, F_ext = %.6g N", q.theta_deg, q.force);
  if (p.adhesive) t += printf_string(" (%.4g F_C)", q.force / p.pc.F_C);
  t += printf_string(", direction %g deg from the vertical; %s, lever %s, rolling model %s, %s geometry\n",
                     q.direction_deg, contact::to_string(s.model), to_string(p.lever), to_string(p.rolling_model),
                     geometry_name(p.compliant));
  if (p.compliant)
    t += printf_string("loaded configuration: theta' = %.6g deg (turned by the springs)\n", (l.psi - p.direction) / deg);
  t += printf_string("contact: F_ne = %.6g N (+ compressive), F_s = %.6g N, M_r = %.6g N m, a = %.6g m\n", l.N, l.T,
                     l.M, l.a);
  t += printf_string("  %-9s %-14s %-14s %s\n", "limit", "demand", "capacity", "margin (1 - demand/capacity)");
  t += printf_string("  %-9s %-14.6g %-14.6g %s   [N]\n", "sliding", m.sliding_demand, m.sliding_capacity,
                     percent(m.sliding).c_str());
  t += printf_string("  %-9s %-14.6g %-14.6g %s   [N m]\n", "rolling", m.rolling_demand, m.rolling_capacity,
                     percent(m.rolling).c_str());
  t += printf_string("  %-9s %-14.6g %-14.6g %s   [N, tension]\n", "pull-off", m.pull_off_demand, m.pull_off_capacity,
                     percent(m.pull_off).c_str());
  t += printf_string("%s: closest limit %s (margin %s)\n", m.holds ? "HOLDS" : "FAILS", to_string(m.closest),
                     percent(m.closest_margin).c_str());
  if (!p.adhesive && p.rolling_model == RollingModel::dem)
    t += "(without adhesion the DEM's rolling resistance k_r = 4F_C(a/a0)^(3/2) vanishes; "
         "--rolling-model pressure gives the paper's Hertz view)\n";
  if (p.adhesive) {
    if (std::isfinite(a.max_force))
      t += printf_string("largest load at this angle: %.6g N (%s binds), %.4g x the applied load\n", a.max_force,
                         to_string(a.binding), q.force > 0.0 ? a.max_force / q.force : std::nan(""));
    else
      t += "largest load at this angle: unlimited (no limit binds up to 1e8 F_C)\n";
  }
  return t;
}

VerificationReport report_verification(std::vector<VerificationPoint> points, const std::vector<Mechanism>& mechanisms,
                                       double wall_time_s) {
  VerificationReport r;
  r.points = std::move(points);
  r.mechanisms = mechanisms;
  r.wall_time_s = wall_time_s;
  for (auto mech : mechanisms) r.agree += tally(r.points, mech).agree;
  return r;
}

json verification_json(const twobody::PairSetup& s, const VerificationReport& r, double margin, bool compliant) {
  json j;
  j["setup"] = twobody::to_json(s);
  j["margin"] = margin;
  j["geometry"] = geometry_name(compliant);
  j["points"] = r.points.size();
  j["agree"] = r.agree;
  j["wall_time_s"] = r.wall_time_s;
  j["by_mechanism"] = by_mechanism(r);
  return j;
}

std::string verification_text(const VerificationReport& r, const std::string& table) {
  std::string t = printf_string("%-8s %9s %14s %6s %8s %8s %12s\n", "line", "theta", "line F [N]", "x line", "expected",
                                "DEM", "onset/line");
  for (const auto& v : r.points)
    t += printf_string("%-8s %9.3f %14.6g %6.2f %8s %8s %12s\n", to_string(v.mechanism), v.theta / deg, v.line_force,
                       v.fraction, v.expect_hold ? "hold" : "fail", v.outcome.held ? "held" : "failed",
                       v.outcome.flagged ? std::to_string(v.outcome.flag_load / v.line_force).c_str() : "-");
  t += printf_string("%d of %zu points agree with the solver (%.2f s); table in %s\n", r.agree, r.points.size(),
                     r.wall_time_s, table.c_str());
  const json tallies = by_mechanism(r);
  for (auto& [name, sm] : tallies.items())
    t += printf_string("  %s: %d points, %d held, %d agree; onset of the law's flag at %+.3f%% .. %+.3f%% of the line\n",
                       name.c_str(), sm.value("points", 0), sm.value("held", 0), sm.value("agree", 0),
                       100.0 * sm.value("onset_min", 0.0), 100.0 * sm.value("onset_max", 0.0));
  return t;
}

}  // namespace adem::equilibrium
