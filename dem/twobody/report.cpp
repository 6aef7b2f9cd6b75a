#include "dem/twobody/report.hpp"

#include <cmath>
#include <sstream>

#include "dem/common/format.hpp"

namespace adem::twobody {

using nlohmann::json;
using common::printf_string;

json to_json(const PairSetup& s) {
  json j;
  j["model"] = contact::to_string(s.model);
  j["radius"] = s.sphere_i.radius;
  j["density"] = s.sphere_i.density;
  if (s.plane) {
    j["partner"] = "plane";
  } else {
    j["partner"] = "sphere";
    j["radius_2"] = s.sphere_j.radius;
    j["density_2"] = s.sphere_j.density;
  }
  for (const contact::MaterialField& f : contact::material_fields) j[f.name] = s.material.*f.member;
  j["time_step_fraction"] = s.time_step_fraction;
  return j;
}

std::string curve_csv(const std::vector<CurvePoint>& points, const contact::PairConstants& pc) {
  const bool scaled = pc.delta_C > 0.0;  // δ_C, F_C exist whenever ω > 0 (also shown for Hertz, to compare)
  std::ostringstream csv;
  csv.precision(12);
  csv << "branch,delta_m,contact_radius_m,force_n,in_contact";
  if (scaled) csv << ",delta_over_delta_c,a_over_a0,force_over_fc";
  csv << "\n";
  for (const auto& p : points) {
    csv << p.branch << ',' << p.delta << ',' << p.contact_radius << ',' << p.force << ',' << (p.in_contact ? 1 : 0);
    if (scaled) csv << ',' << p.delta / pc.delta_C << ',' << p.contact_radius / pc.a0 << ',' << p.force / pc.F_C;
    csv << "\n";
  }
  return csv.str();
}

json collision_json(const PairSetup& s, const CollisionResult& r) {
  json j;
  j["setup"] = to_json(s);
  j["impact_speed"] = r.impact_speed;
  j["outcome"] = r.outcome;
  j["stuck"] = r.stuck;
  j["rebound_speed"] = r.rebound_speed;
  j["restitution"] = r.restitution;
  j["contact_duration"] = r.contact_duration;
  j["peak_overlap"] = r.peak_overlap;
  j["peak_overlap_over_delta_c"] = r.peak_overlap_over_delta_c;
  j["peak_force"] = r.peak_force;
  j["energy_ratio"] = r.energy_ratio;
  j["sticking_speed_undamped"] = r.sticking_speed_undamped;
  j["time_step"] = r.time_step;
  j["steps"] = r.steps;
  return j;
}

std::string collision_text(const PairSetup& s, const CollisionResult& r) {
  std::string t = printf_string("impact speed      %.6g m/s (%s, %s)\n", r.impact_speed, contact::to_string(s.model),
                                s.plane ? "sphere-plane" : "sphere-sphere");
  t += printf_string("outcome           %s%s\n", r.outcome.c_str(), r.stuck ? " (stuck)" : "");
  t += printf_string("rebound speed     %.6g m/s\n", r.rebound_speed);
  t += printf_string("restitution       %.6g\n", r.restitution);
  t += printf_string("contact duration  %.6g s\n", r.contact_duration);
  t += printf_string("peak overlap      %.6g m", r.peak_overlap);
  if (r.peak_overlap_over_delta_c > 0.0) t += printf_string(" (%.4g delta_C)", r.peak_overlap_over_delta_c);
  t += printf_string("\npeak force        %.6g N\n", r.peak_force);
  if (r.sticking_speed_undamped > 0.0)
    t += printf_string("undamped sticking speed sqrt(2W/m*) = %.6g m/s\n", r.sticking_speed_undamped);
  t += printf_string("time step         %.4g s, %ld steps\n", r.time_step, r.steps);
  return t;
}

json pulloff_json(const PairSetup& s, const PulloffResult& r) {
  const contact::PairConstants pc = pair_constants(s);
  json j;
  j["setup"] = to_json(s);
  j["separation_speed"] = r.speed;
  j["critical_force"] = pc.F_C;
  j["critical_overlap"] = pc.delta_C;
  j["peak_tension"] = r.peak_tension;
  j["peak_tension_over_fc"] = r.peak_tension_over_fc;
  j["break_overlap"] = r.break_overlap;
  j["break_overlap_over_delta_c"] = r.break_overlap_over_delta_c;
  j["snap_in_force_over_fc"] = r.snap_in_force_over_fc;
  j["damping_force_over_fc"] = r.damping_force_over_fc;
  j["steps"] = r.steps;
  return j;
}

std::string pulloff_text(const PairSetup& s, const PulloffResult& r) {
  const contact::PairConstants pc = pair_constants(s);
  std::string t = printf_string("F_C = 1.5*pi*w*R       %.6g N,  delta_C %.6g m\n", pc.F_C, pc.delta_C);
  t += printf_string("peak tension / F_C     %.6f\n", r.peak_tension_over_fc);
  t += printf_string("break overlap / delta_C %.6f\n", r.break_overlap_over_delta_c);
  t += printf_string("snap-in force / F_C    %.6f\n", r.snap_in_force_over_fc);
  t += printf_string("dashpot share / F_C    %.3g (separation speed %.3g m/s)\n", r.damping_force_over_fc, r.speed);
  return t;
}

std::string pulloff_curve_csv(const PairSetup& s, const PulloffResult& r) {
  const contact::PairConstants pc = pair_constants(s);
  std::ostringstream csv;
  csv.precision(12);
  csv << "branch,delta_m,force_n,contact_radius_m,in_contact,delta_over_delta_c,force_over_fc\n";
  for (const auto& p : r.curve)
    csv << p.branch << ',' << p.delta << ',' << p.force << ',' << p.contact_radius << ',' << (p.in_contact ? 1 : 0)
        << ',' << p.delta / pc.delta_C << ',' << p.force / pc.F_C << "\n";
  return csv.str();
}

json threshold_json(const PairSetup& s, const ThresholdResult& r, double fraction) {
  json j;
  j["setup"] = to_json(s);
  j["mode"] = r.mode;
  j["fraction"] = fraction;
  j["limit"] = r.limit;
  j["applied"] = r.applied;
  j["held"] = r.held;
  j["final_rate"] = r.final_rate;
  return j;
}

std::string threshold_text(const ThresholdResult& r) {
  return printf_string("%s: limit %.6g, applied %.6g (%.3g x limit): %s\n", r.mode.c_str(), r.limit, r.applied,
                       r.applied / r.limit, r.held ? "held" : "slipped");
}

std::string restitution_csv(const std::vector<RestitutionRow>& rows) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "speed_m_s,jkr_sphere,jkr_plane,hertz_sphere\n";
  for (const auto& r : rows) csv << r.speed << ',' << r.jkr_sphere << ',' << r.jkr_plane << ',' << r.hertz_sphere << "\n";
  return csv.str();
}

}  // namespace adem::twobody
