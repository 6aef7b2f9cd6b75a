#include "dem/twobody/experiments.hpp"

#include <algorithm>
#include <cmath>

#include "dem/common/check.hpp"
#include "dem/contact/damping.hpp"
#include "dem/twobody/two_body.hpp"

namespace adem::twobody {

using contact::NormalModel;
using contact::PairConstants;

void validate(const PairSetup& s) {
  contact::validate(s.material);
  contact::validate(s.sphere_i);
  if (!s.plane) {
    check::positive("particle.radius_2", s.sphere_j.radius, "m");
    check::positive("particle.density_2", s.sphere_j.density, "kg/m^3");
  }
  check::in_range("run.time_step_fraction", s.time_step_fraction, 0.0, 1.0, true, false);
}

PairConstants pair_constants(const PairSetup& s) {
  return s.plane ? contact::make_plane_pair(s.material, s.sphere_i)
                 : contact::make_pair(s.material, s.sphere_i, s.sphere_j);
}

contact::AnyContactLaw contact_law(const PairSetup& s) {
  return contact::make_contact_law(s.model, s.material);
}

namespace {
NormalModel effective_model(const PairSetup& s) {
  return contact::effective_model(s.model, s.material);
}
}  // namespace

double time_step(const PairSetup& s, double impact_speed) {
  const PairConstants pc = pair_constants(s);
  const contact::TimeScales ts = contact::time_scales(pc, effective_model(s), impact_speed);
  const double dt = s.time_step_fraction * ts.shortest();
  if (dt > ts.stability_limit)
    throw InputError("run.time_step_fraction",
                     "gives dt = " + check::format_value(dt) + " s above the stability limit " +
                         check::format_value(ts.stability_limit) + " s; must be <= " +
                         check::format_value(ts.stability_limit / ts.shortest()));
  return dt;
}

double undamped_sticking_speed(const PairConstants& pc) {
  if (pc.F_C <= 0.0) return 0.0;
  const double W = contact::jkr::hysteresis_energy_ratio() * pc.F_C * pc.delta_C;
  return std::sqrt(2.0 * W / pc.m_eff);
}

CollisionResult collide(const PairSetup& s, double speed, double max_periods) {
  validate(s);
  check::positive("speed", speed, "m/s");
  const PairConstants pc = pair_constants(s);
  const NormalModel model = effective_model(s);
  const double dt = time_step(s, speed);
  const contact::TimeScales ts = contact::time_scales(pc, model, speed);
  const bool adhesive = model == NormalModel::jkr;

  // Start just apart (gap v·dt/2) so that the first step makes the contact; centre-of-mass frame.
  const double gap = 0.5 * speed * dt;
  TwoBody sim = [&] {
    if (s.plane) {
      Body i = make_body(s.sphere_i, Vec3(0, 0, s.sphere_i.radius + gap), Vec3(0, 0, -speed));
      return TwoBody(contact_law(s), pc, i);
    }
    const double mi = s.sphere_i.mass(), mj = s.sphere_j.mass();
    Body i = make_body(s.sphere_i, Vec3::Zero(), Vec3(speed * mj / (mi + mj), 0, 0));
    Body j = make_body(s.sphere_j, Vec3(s.sphere_i.radius + s.sphere_j.radius + gap, 0, 0),
                       Vec3(-speed * mi / (mi + mj), 0, 0));
    return TwoBody(contact_law(s), pc, i, j);
  }();

  CollisionResult r;
  r.impact_speed = speed;
  r.time_step = dt;
  r.sticking_speed_undamped = adhesive ? undamped_sticking_speed(pc) : 0.0;
  const double ke0 = sim.kinetic_energy();
  // Energy a bound contact would need to reach the break at δ = -δ_C (the stored energy there).
  const double W = adhesive ? contact::jkr::hysteresis_energy_ratio() * pc.F_C * pc.delta_C : 0.0;
  const double t_max = max_periods * std::max(ts.collision, adhesive ? ts.jkr : 0.0);
  double t_made = -1.0;
  r.outcome = "time_limit";
  while (sim.time() < t_max) {
    sim.step(dt);
    ++r.steps;
    const auto& c = sim.contact();
    const contact::Kinematics k = sim.kinematics();
    if (c.made && t_made < 0.0) t_made = sim.time();
    if (c.in_contact) {
      r.peak_overlap = std::max(r.peak_overlap, k.delta);
      r.peak_force = std::max(r.peak_force, c.normal_force);
      // Bound for ever: the dashpot only removes energy, and what is left cannot reach the break. The run goes
      // on to the end of the first compression so that the peak overlap and force are those of the impact.
      if (r.outcome != "bound" && adhesive &&
          sim.kinetic_energy() + sim.stored_normal_energy() < (1.0 - 1e-3) * W) {
        r.outcome = "bound";
      }
      if (r.outcome == "bound" && k.delta_rate <= 0.0) break;
    } else if (t_made >= 0.0 && k.delta_rate < 0.0) {
      r.outcome = "rebound";
      r.rebound_speed = -k.delta_rate;
      break;
    }
  }
  r.stuck = r.outcome != "rebound";
  r.contact_duration = t_made >= 0.0 ? sim.time() - t_made : 0.0;
  r.restitution = r.rebound_speed / speed;
  r.energy_ratio = sim.kinetic_energy() / ke0;
  if (adhesive) r.peak_overlap_over_delta_c = r.peak_overlap / pc.delta_C;
  return r;
}

PulloffResult pulloff(const PairSetup& s, double speed, double max_overlap_over_delta_c, double resolution,
                      bool record_curve) {
  validate(s);
  if (effective_model(s) != NormalModel::jkr)
    throw InputError("model", "pulloff needs the jkr model with work of adhesion > 0");
  check::finite("speed", speed);
  check::in_range("max_overlap_over_delta_c", max_overlap_over_delta_c, 0.0, 100.0, true, false);
  check::in_range("resolution", resolution, 1e-7, 0.1);
  const PairConstants pc = pair_constants(s);
  const double eta_N = contact::damping::normal_coefficient(pc.alpha, pc.m_eff, 4.0 / 3.0 * pc.E * pc.a0);
  if (speed <= 0.0) speed = eta_N > 0.0 ? std::min(1e-3, 1e-4 * pc.F_C / eta_N) : 1e-3;
  const double dt = resolution * pc.delta_C / speed;
  const double ri = s.sphere_i.radius, rj = s.plane ? 0.0 : s.sphere_j.radius;

  // Body i is driven (fixed, prescribed velocity); j is fixed at rest, or the plane.
  Body i = make_body(s.sphere_i, Vec3::Zero());
  i.fixed = true;
  auto place = [&](double delta) {
    return s.plane ? Vec3(0, 0, ri - delta) : Vec3(-(ri + rj - delta), 0, 0);
  };
  const Vec3 toward = s.plane ? Vec3(0, 0, -1) : Vec3(1, 0, 0);
  i.x = place(-0.5 * pc.delta_C);
  i.v = speed * toward;
  TwoBody sim = [&] {
    if (s.plane) return TwoBody(contact_law(s), pc, i);
    Body j = make_body(s.sphere_j, Vec3::Zero());
    j.fixed = true;
    return TwoBody(contact_law(s), pc, i, j);
  }();

  PulloffResult r;
  r.speed = speed;
  bool retracting = false;
  const double delta_max = max_overlap_over_delta_c * pc.delta_C;
  const long max_steps = static_cast<long>(4.0 * (max_overlap_over_delta_c + 2.0) / resolution) + 10;
  for (long n = 0; n < max_steps; ++n) {
    sim.step(dt);
    ++r.steps;
    const auto& c = sim.contact();
    const double delta = sim.kinematics().delta;
    if (record_curve)
      r.curve.push_back({retracting ? "retract" : "approach", delta, c.normal_force, c.contact_radius, c.in_contact});
    if (c.made) r.snap_in_force_over_fc = c.normal_force / pc.F_C;
    if (!retracting && delta >= delta_max) {
      retracting = true;
      sim.body_i().v = -speed * toward;
      continue;
    }
    if (retracting) {
      if (c.in_contact) {
        r.peak_tension = std::max(r.peak_tension, -c.normal_force);
        r.break_overlap = delta;
      } else if (delta < -1.5 * pc.delta_C) {
        break;
      }
    }
  }
  r.peak_tension_over_fc = r.peak_tension / pc.F_C;
  r.break_overlap_over_delta_c = r.break_overlap / pc.delta_C;
  r.damping_force_over_fc = eta_N * speed / pc.F_C;
  return r;
}

std::vector<CurvePoint> curve(const PairSetup& s, double delta_min, double delta_max, int points) {
  validate(s);
  if (!(delta_max > delta_min)) throw InputError("max-overlap", "must be larger than the smallest overlap");
  if (points < 2) throw InputError("points", "must be >= 2");
  const PairConstants pc = pair_constants(s);
  const contact::AnyContactLaw law = contact_law(s);
  contact::ContactHistory h;
  std::vector<CurvePoint> out;
  out.reserve(2 * static_cast<std::size_t>(points));
  const double step = (delta_max - delta_min) / (points - 1);
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < points; ++k) {
      const double delta = pass == 0 ? delta_min + k * step : delta_max - k * step;
      contact::Kinematics kin;
      kin.n = Vec3::UnitX();
      kin.delta = delta;
      kin.lever_i = s.sphere_i.radius - 0.5 * delta;
      kin.lever_j = s.plane ? 0.0 : s.sphere_j.radius - 0.5 * delta;
      const auto c = std::visit([&](const auto& l) { return l.evaluate(pc, kin, h, 0.0); }, law);
      out.push_back({pass == 0 ? "approach" : "retract", delta, c.normal_force, c.contact_radius, c.in_contact});
    }
  }
  return out;
}

ThresholdMode parse_threshold_mode(const std::string& key, const std::string& name) {
  if (name == "sliding") return ThresholdMode::sliding;
  if (name == "rolling") return ThresholdMode::rolling;
  if (name == "twisting") return ThresholdMode::twisting;
  throw InputError(key, "must be one of sliding, rolling, twisting, got '" + name + "'");
}

ThresholdResult threshold(const PairSetup& s, ThresholdMode mode, double fraction, double ramp_periods) {
  validate(s);
  if (s.plane) throw InputError("plane", "threshold tests use two equal spheres");
  if (effective_model(s) != NormalModel::jkr)
    throw InputError("model", "threshold tests need the jkr model with work of adhesion > 0");
  check::positive("fraction", fraction);
  const PairConstants pc = pair_constants(s);
  const double ri = s.sphere_i.radius, rj = s.sphere_j.radius;
  // JKR zero-load equilibrium: x = 1, δ = (2/3)·6^(1/3)·δ_C, a = a0, F_ne = 0, F_crit = 2μF_C.
  const double delta_eq = contact::jkr::overlap_ratio(1.0) * pc.delta_C;
  Body i = make_body(s.sphere_i, Vec3::Zero());
  Body j = make_body(s.sphere_j, Vec3(ri + rj - delta_eq, 0, 0));
  const double F_crit = contact::sliding::critical_force(pc.friction, 0.0, pc.F_C);
  const contact::TimeScales ts = contact::time_scales(pc, NormalModel::jkr, 1e-3);
  ThresholdResult r;
  Vec3 load_dir = Vec3::UnitY();
  double period = 0.0;
  switch (mode) {
    case ThresholdMode::sliding:
      r.mode = "sliding";
      r.limit = F_crit;
      load_dir = Vec3::UnitY();
      i.lock_rotation = j.lock_rotation = true;
      period = ts.sliding;
      break;
    case ThresholdMode::rolling:
      r.mode = "rolling";
      r.limit = contact::rolling::stiffness(pc.F_C, 1.0) * pc.xi_crit;
      load_dir = Vec3::UnitZ();
      period = ts.rolling;
      break;
    case ThresholdMode::twisting:
      r.mode = "twisting";
      r.limit = pc.twisting_limit_factor * pc.a0 * F_crit;
      load_dir = Vec3::UnitX();
      period = ts.twisting;
      break;
  }
  TwoBody sim(contact_law(s), pc, i, j);
  const double dt = s.time_step_fraction * ts.shortest();
  const double t_ramp = ramp_periods * period, t_end = 2.0 * t_ramp;
  bool yielded = false;
  while (sim.time() < t_end) {
    const double load = fraction * r.limit * std::min(1.0, sim.time() / t_ramp);
    const Vec3 L = load * load_dir;
    if (mode == ThresholdMode::sliding) {
      sim.body_i().force_ext = -L;
      sim.body_j().force_ext = L;
    } else {
      sim.body_i().torque_ext = L;
      sim.body_j().torque_ext = -L;
    }
    sim.step(dt);
    const auto& c = sim.contact();
    if (!c.in_contact) {
      yielded = true;
      break;
    }
    yielded = yielded || (mode == ThresholdMode::sliding && c.sliding) ||
              (mode == ThresholdMode::rolling && c.rolling_plastic) ||
              (mode == ThresholdMode::twisting && c.twisting_slip);
    r.applied = load;
  }
  const contact::Kinematics k = sim.kinematics();
  switch (mode) {
    case ThresholdMode::sliding: r.final_rate = k.v_slip.norm(); break;
    case ThresholdMode::rolling: r.final_rate = (k.omega_rel - k.omega_rel.dot(k.n) * k.n).norm(); break;
    case ThresholdMode::twisting: r.final_rate = std::abs(k.omega_rel.dot(k.n)); break;
  }
  r.held = !yielded;
  return r;
}

std::vector<RestitutionRow> restitution_sweep(const PairSetup& s, double v_min, double v_max, int points) {
  check::positive("v_min", v_min, "m/s");
  check::in_range("v_max", v_max, v_min, 1e3);
  if (points < 2) throw InputError("points", "must be >= 2, got " + std::to_string(points));
  PairSetup plane = s;
  plane.plane = true;
  PairSetup hertz = s;
  hertz.model = contact::NormalModel::hertz;
  std::vector<RestitutionRow> rows;
  for (int k = 0; k < points; ++k) {
    const double v = v_min * std::pow(10.0, std::log10(v_max / v_min) * k / (points - 1));
    const CollisionResult a = collide(s, v), b = collide(plane, v), c = collide(hertz, v);
    rows.push_back({v, a.restitution, b.restitution, c.restitution, a.stuck});
  }
  return rows;
}

double largest_sticking_speed(const std::vector<RestitutionRow>& rows) {
  double v = 0.0;
  for (const auto& r : rows)
    if (r.jkr_sphere_stuck) v = r.speed;
  return v;
}

}  // namespace adem::twobody
