#include "equilibrium/diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>

#include "dem/common/check.hpp"
#include "dem/contact/constants.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/h5.hpp"
#include "equilibrium/solver.hpp"

namespace adem::equilibrium {

using contact::pi;

Axis parse_axis(const std::string& key, const std::string& name) {
  if (name == "newton") return Axis::newton;
  if (name == "fc") return Axis::fc;
  if (name == "weight") return Axis::weight;
  throw InputError(key, "must be one of newton, fc, weight, got '" + name + "'");
}

const char* to_string(Axis a) {
  switch (a) {
    case Axis::newton: return "newton";
    case Axis::weight: return "weight";
    case Axis::fc: break;
  }
  return "fc";
}

const char* axis_label(Axis a) {
  switch (a) {
    case Axis::newton: return "force_n";
    case Axis::weight: return "force_over_weight";
    case Axis::fc: break;
  }
  return "force_over_fc";
}

void validate(const DiagramOptions& o) {
  twobody::PairSetup s = o.setup;
  if (s.model != contact::NormalModel::jkr)
    throw InputError("model", "the diagram shows the JKR lines and the Hertz line together; keep the jkr model");
  check::positive("material.work_of_adhesion", s.material.work_of_adhesion, "J/m^2 for the JKR lines");
  if (o.radii.empty()) throw InputError("radii", "must list at least one radius");
  for (double r : o.radii) check::positive("radii", r, "m");
  check::non_negative("radius_2", o.radius_2, "m");
  s.sphere_i.radius = o.radii.front();
  s.sphere_j.radius = o.radius_2 > 0.0 ? o.radius_2 : o.radii.front();
  s.sphere_j.density = s.sphere_i.density;
  twobody::validate(s);
  check::non_negative("force_min", o.force_min);
  check::non_negative("force_max", o.force_max);
  if ((o.force_min > 0.0) != (o.force_max > 0.0) || (o.force_min > 0.0 && !(o.force_max > o.force_min)))
    throw InputError("force_max", "give both --force-min and --force-max with 0 < min < max, got " +
                                      check::format_value(o.force_min) + ", " + check::format_value(o.force_max));
  if (o.points < 2 || o.points > 100000)
    throw InputError("points", "must be in [2, 100000], got " + std::to_string(o.points));
  if (o.angles < 2 || o.angles > 10000)
    throw InputError("angles", "must be in [2, 10000], got " + std::to_string(o.angles));
}

std::string radius_tag(double r) {
  std::ostringstream s;
  s << std::setprecision(6) << r * 1e6 << "um";
  return s.str();
}

namespace {

constexpr double deg = 180.0 / pi;

twobody::PairSetup setup_for(const DiagramOptions& o, double r, contact::NormalModel model) {
  twobody::PairSetup s = o.setup;
  s.model = model;
  s.sphere_i.radius = r;
  s.sphere_j.radius = o.radius_2 > 0.0 ? o.radius_2 : r;
  s.sphere_j.density = s.sphere_i.density;
  return s;
}

double axis_unit(Axis a, double F_C, double weight) {
  switch (a) {
    case Axis::newton: return 1.0;
    case Axis::weight: return weight;
    case Axis::fc: break;
  }
  return F_C;
}

}  // namespace

Diagram compute_diagram(const DiagramOptions& o) {
  validate(o);
  Diagram d;
  d.axis = o.axis;
  d.lever = o.lever;

  // Per-radius problems: JKR with the DEM's rolling law, JKR with the pressure view, Hertz with the pressure view.
  struct Set {
    Problem jkr, pressure, hertz;
  };
  std::vector<Set> sets;
  for (double r : o.radii) {
    Set st;
    st.jkr = make_problem(setup_for(o, r, contact::NormalModel::jkr), 0.0, o.lever, RollingModel::dem);
    st.pressure = make_problem(setup_for(o, r, contact::NormalModel::jkr), 0.0, o.lever, RollingModel::pressure);
    st.hertz = make_problem(setup_for(o, r, contact::NormalModel::hertz), 0.0, o.lever, RollingModel::pressure);
    RadiusLines rl;
    rl.radius = r;
    rl.radius_2 = o.setup.plane ? infinity : (o.radius_2 > 0.0 ? o.radius_2 : r);
    rl.F_C = st.jkr.pc.F_C;
    rl.weight = contact::Sphere{r, o.setup.sphere_i.density}.mass() * contact::gravity;
    rl.unit = axis_unit(o.axis, rl.F_C, rl.weight);
    d.lines.push_back(rl);
    sets.push_back(st);
  }

  // Force axis: 1e-3 ... 1e3 of the smallest/largest unit (F_C or the weight, or F_C in newtons), log-spaced.
  double lo = o.force_min, hi = o.force_max;
  if (lo == 0.0) {
    lo = infinity;
    hi = 0.0;
    for (const RadiusLines& rl : d.lines) {
      const double scale = rl.F_C / rl.unit;  // F_C in axis units
      lo = std::min(lo, 1e-3 * scale);
      hi = std::max(hi, 1e3 * scale);
    }
  }
  d.force_axis.resize(static_cast<std::size_t>(o.points));
  for (int k = 0; k < o.points; ++k)
    d.force_axis[static_cast<std::size_t>(k)] = lo * std::pow(hi / lo, static_cast<double>(k) / (o.points - 1));

  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Set& st = sets[i];
    RadiusLines& rl = d.lines[i];
    for (double fa : d.force_axis) {
      const double F = fa * rl.unit;
      const double ts = max_angle(st.jkr, Limit::sliding, F) * deg;
      const double tr = max_angle(st.jkr, Limit::rolling, F) * deg;
      const double tp = max_angle(st.pressure, Limit::rolling, F) * deg;
      const double th = std::min(max_angle(st.hertz, Limit::sliding, F), max_angle(st.hertz, Limit::rolling, F)) * deg;
      rl.theta_sliding.push_back(ts);
      rl.theta_rolling.push_back(tr);
      rl.theta_pressure.push_back(tp);
      rl.theta_hertz.push_back(th);
      rl.theta_region.push_back(std::min(ts, tr));
      rl.theta_region_pressure.push_back(std::min(ts, tp));
    }
  }

  // F_max(θ): closed forms vs the NLopt solver.
  for (int k = 0; k < o.angles; ++k) d.angles_deg.push_back(90.0 * k / (o.angles - 1));
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Set& st = sets[i];
    RadiusLines& rl = d.lines[i];
    const double c = st.jkr.pc.xi_crit / st.jkr.r1;
    for (double a : d.angles_deg) {
      const double theta = a / deg;
      const double Fs = sliding_line_force(st.jkr.pc.friction, rl.F_C, theta);
      const double Fr = st.jkr.lever == Lever::radius ? rolling_line_force(rl.F_C, c, theta) : max_force_bracket(
                            [&] { Problem q = st.jkr; q.sliding = false; return q; }(), theta).force;
      const Solution sol = max_force(st.jkr, theta);
      const Solution sp = max_force(st.pressure, theta);
      rl.nlopt_fallbacks += sol.fallback_used + sp.fallback_used;
      rl.force_sliding.push_back(Fs);
      rl.force_rolling.push_back(Fr);
      rl.force_nlopt.push_back(sol.force);
      rl.force_pressure.push_back(sp.force);
      rl.force_hertz_min.push_back(a < 90.0 && std::tan(theta) <= st.hertz.pc.friction
                                       ? hertz_line_force(st.hertz.pc.E, st.hertz.pc.R, st.hertz.r1, theta)
                                       : infinity);
      const double ref = std::min(Fs, Fr);
      if (std::isfinite(ref) && std::isfinite(sol.force))
        rl.max_rel_disagreement = std::max(rl.max_rel_disagreement, std::abs(sol.force / ref - 1.0));
      else if (std::isfinite(ref) != std::isfinite(sol.force))
        rl.max_rel_disagreement = infinity;
    }
    d.max_rel_disagreement = std::max(d.max_rel_disagreement, rl.max_rel_disagreement);
  }
  return d;
}

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

}  // namespace

void write_lines_csv(const Diagram& d, const std::filesystem::path& path) {
  std::ostringstream s;
  s << axis_label(d.axis);
  for (const RadiusLines& rl : d.lines) {
    const std::string t = radius_tag(rl.radius);
    s << ",force_n_" << t << ",theta_sliding_deg_" << t << ",theta_rolling_deg_" << t << ",theta_pressure_deg_" << t
      << ",theta_hertz_deg_" << t << ",theta_region_deg_" << t << ",theta_region_pressure_deg_" << t;
  }
  s << "\n";
  for (std::size_t k = 0; k < d.force_axis.size(); ++k) {
    s << num(d.force_axis[k]);
    for (const RadiusLines& rl : d.lines)
      s << ',' << num(d.force_axis[k] * rl.unit) << ',' << num(rl.theta_sliding[k]) << ',' << num(rl.theta_rolling[k])
        << ',' << num(rl.theta_pressure[k]) << ',' << num(rl.theta_hertz[k]) << ',' << num(rl.theta_region[k]) << ','
        << num(rl.theta_region_pressure[k]);
    s << "\n";
  }
  io::write_text_atomically(path, s.str());
}

void write_forces_csv(const Diagram& d, const std::filesystem::path& path) {
  std::ostringstream s;
  s << "theta_deg";
  for (const RadiusLines& rl : d.lines) {
    const std::string t = radius_tag(rl.radius);
    s << ",sliding_force_n_" << t << ",rolling_force_n_" << t << ",nlopt_force_n_" << t << ",pressure_force_n_" << t
      << ",hertz_min_force_n_" << t;
  }
  s << "\n";
  for (std::size_t k = 0; k < d.angles_deg.size(); ++k) {
    s << num(d.angles_deg[k]);
    for (const RadiusLines& rl : d.lines)
      s << ',' << num(rl.force_sliding[k]) << ',' << num(rl.force_rolling[k]) << ',' << num(rl.force_nlopt[k]) << ','
        << num(rl.force_pressure[k]) << ',' << num(rl.force_hertz_min[k]);
    s << "\n";
  }
  io::write_text_atomically(path, s.str());
}

void write_h5(const Diagram& d, const DiagramOptions& o, const std::filesystem::path& path,
              const std::vector<std::pair<std::string, std::string>>& attributes) {
  io::H5Writer w(path);
  const auto& m = o.setup.material;
  w.attribute("/", "description", std::string("two-particle equilibrium diagram (adem equilibrium diagram)"));
  w.attribute("/", "axis", std::string(to_string(d.axis)));
  w.attribute("/", "lever", std::string(to_string(d.lever)));
  w.attribute("/", "partner", std::string(o.setup.plane ? "plane" : "sphere"));
  w.attribute("/", "youngs_modulus", m.youngs_modulus);
  w.attribute("/", "poisson_ratio", m.poisson_ratio);
  w.attribute("/", "work_of_adhesion", m.work_of_adhesion);
  w.attribute("/", "friction", m.friction);
  w.attribute("/", "critical_rolling_angle", m.critical_rolling_angle);
  w.attribute("/", "critical_rolling_length", m.critical_rolling_length);
  w.attribute("/", "density", o.setup.sphere_i.density);
  w.attribute("/", "max_rel_disagreement_nlopt", d.max_rel_disagreement);
  for (const auto& [k, v] : attributes) w.attribute("/", k, v);
  const std::vector<std::size_t> nf{d.force_axis.size()}, na{d.angles_deg.size()};
  w.dataset(std::string("/") + axis_label(d.axis), d.force_axis, nf);
  w.dataset("/theta_deg", d.angles_deg, na);
  for (std::size_t i = 0; i < d.lines.size(); ++i) {
    const RadiusLines& rl = d.lines[i];
    const std::string g = "/radius_" + std::to_string(i);
    w.group(g);
    w.attribute(g, "radius", rl.radius);
    w.attribute(g, "radius_2", rl.radius_2);
    w.attribute(g, "critical_force", rl.F_C);
    w.attribute(g, "weight", rl.weight);
    w.attribute(g, "axis_unit_n", rl.unit);
    w.attribute(g, "max_rel_disagreement_nlopt", rl.max_rel_disagreement);
    w.attribute(g, "nlopt_fallbacks", static_cast<std::int64_t>(rl.nlopt_fallbacks));
    std::vector<double> fn;
    for (double fa : d.force_axis) fn.push_back(fa * rl.unit);
    w.dataset(g + "/force_n", fn, nf);
    w.dataset(g + "/theta_sliding_deg", rl.theta_sliding, nf);
    w.dataset(g + "/theta_rolling_deg", rl.theta_rolling, nf);
    w.dataset(g + "/theta_pressure_deg", rl.theta_pressure, nf);
    w.dataset(g + "/theta_hertz_deg", rl.theta_hertz, nf);
    w.dataset(g + "/theta_region_deg", rl.theta_region, nf);
    w.dataset(g + "/theta_region_pressure_deg", rl.theta_region_pressure, nf);
    w.dataset(g + "/sliding_force_n", rl.force_sliding, na);
    w.dataset(g + "/rolling_force_n", rl.force_rolling, na);
    w.dataset(g + "/nlopt_force_n", rl.force_nlopt, na);
    w.dataset(g + "/pressure_force_n", rl.force_pressure, na);
    w.dataset(g + "/hertz_min_force_n", rl.force_hertz_min, na);
  }
  w.commit();
}

LineSummary summarize(const RadiusLines& rl) {
  LineSummary s;
  s.sliding_at_90_over_fc = rl.force_sliding.back() / rl.F_C;
  s.rolling_at_90_over_fc = rl.force_rolling.back() / rl.F_C;
  s.pressure_at_90_over_fc = rl.force_pressure.back() / rl.F_C;
  for (double th : rl.theta_hertz) s.hertz_max_angle_deg = std::max(s.hertz_max_angle_deg, th);
  return s;
}

}  // namespace adem::equilibrium
