#include "equilibrium/balance.hpp"

#include <algorithm>
#include <cmath>

#include "dem/common/check.hpp"
#include "dem/contact/hertz.hpp"
#include "dem/contact/jkr.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"

namespace adem::equilibrium {

using contact::pi;

Lever parse_lever(const std::string& key, const std::string& name) {
  if (name == "radius") return Lever::radius;
  if (name == "contact-point" || name == "contact_point") return Lever::contact_point;
  throw InputError(key, "must be one of radius, contact-point, got '" + name + "'");
}

RollingModel parse_rolling_model(const std::string& key, const std::string& name) {
  if (name == "dem") return RollingModel::dem;
  if (name == "pressure") return RollingModel::pressure;
  throw InputError(key, "must be one of dem, pressure, got '" + name + "'");
}

bool parse_compliant_geometry(const std::string& key, const std::string& name) {
  if (name == "rigid") return false;
  if (name == "compliant") return true;
  throw InputError(key, "must be one of rigid, compliant, got '" + name + "'");
}

const char* geometry_name(bool compliant) { return compliant ? "compliant" : "rigid"; }

const char* to_string(Lever l) { return l == Lever::radius ? "radius" : "contact-point"; }
const char* to_string(RollingModel m) { return m == RollingModel::dem ? "dem" : "pressure"; }
const char* to_string(Limit l) {
  switch (l) {
    case Limit::sliding: return "sliding";
    case Limit::rolling: return "rolling";
    case Limit::pull_off: return "pull_off";
    case Limit::none: break;
  }
  return "none";
}

Problem make_problem(const twobody::PairSetup& s, double direction, Lever lever, RollingModel rolling_model) {
  twobody::validate(s);
  check::in_range("direction", direction, -pi / 2.0, pi / 2.0);
  Problem p;
  p.pc = twobody::pair_constants(s);
  p.adhesive = contact::adhesive(s.model, s.material);
  if (!p.adhesive) {  // Hertz: the ω → 0 limit, no adhesion scales (pair constants carry them whenever ω > 0)
    p.pc.F_C = 0.0;
    p.pc.a0 = 0.0;
    p.pc.delta_C = 0.0;
  }
  p.r1 = s.sphere_i.radius;
  p.direction = direction;
  p.lever = lever;
  p.rolling_model = rolling_model;
  return p;
}

double hertz_overlap_from_load(double R, double E, double N) {
  if (!(N > 0.0)) return 0.0;
  const double d32 = 3.0 * N / (4.0 * E * std::sqrt(R));  // δ^(3/2)
  return std::cbrt(d32 * d32);
}

namespace {
// x = a/a0 for a JKR load N (stable, load-controlled branch).
double jkr_x(const Problem& p, double N) { return contact::jkr::contact_radius_ratio_from_load(N / p.pc.F_C); }
}  // namespace

double contact_radius(const Problem& p, double N) {
  if (p.adhesive) return p.pc.a0 * jkr_x(p, N);
  return contact::hertz::contact_radius(p.pc.R, hertz_overlap_from_load(p.pc.R, p.pc.E, N));
}

double overlap(const Problem& p, double N) {
  if (p.adhesive) return p.pc.delta_C * contact::jkr::overlap_ratio(jkr_x(p, N));
  return hertz_overlap_from_load(p.pc.R, p.pc.E, N);
}

double lever_arm(const Problem& p, double N) {
  return p.lever == Lever::radius ? p.r1 : p.r1 - 0.5 * overlap(p, N);
}

double sliding_capacity(const Problem& p, double N) {
  return contact::sliding::critical_force(p.pc.friction, N, p.pc.F_C);
}

double tension_capacity(const Problem& p) { return p.pc.F_C; }

double rolling_capacity(const Problem& p, double N) {
  if (p.rolling_model == RollingModel::dem)  // k_r·ξ_crit; zero without adhesion (k_r ∝ F_C)
    return p.adhesive ? contact::rolling::stiffness(p.pc.F_C, jkr_x(p, N)) * p.pc.xi_crit : 0.0;
  // Pressure view: rear force down to -f_t, front f_front = N + f_t, torque (f_front - f_rear)·a = a·(N + 2f_t).
  const double f_t = tension_capacity(p);
  return std::max(0.0, contact_radius(p, N) * (N + 2.0 * f_t));
}

double compliance_rotation(const Problem& p, double N, double T, double M) {
  if (p.pc.plane) return 0.0;
  const double a = contact_radius(p, N);
  if (!(a > 0.0)) return 0.0;
  double shift = T / contact::sliding::stiffness(p.pc.G, a);  // ξ_s
  if (p.rolling && p.adhesive) {
    const double k_r = contact::rolling::stiffness(p.pc.F_C, a / p.pc.a0);
    shift += lever_arm(p, N) / p.pc.R * M / k_r;  // (l/R)·ξ_r
  }
  return shift / (p.r1 + p.pc.r_j - overlap(p, N));
}

namespace {
Loads loads_at(const Problem& p, double psi, double F) {
  Loads l;
  l.psi = psi;
  l.F = F;
  l.N = F * std::cos(l.psi);
  l.T = F * std::sin(l.psi);
  const bool attached = l.N >= -tension_capacity(p);
  l.a = attached ? contact_radius(p, l.N) : 0.0;
  l.l = attached ? lever_arm(p, l.N) : p.r1;
  l.M = l.T * l.l;
  if (l.a > 0.0) {
    l.f_front = 0.5 * (l.N + std::abs(l.M) / l.a);
    l.f_rear = 0.5 * (l.N - std::abs(l.M) / l.a);
  }
  return l;
}
}  // namespace

Loads loads(const Problem& p, double theta, double F) {
  const double psi0 = theta + p.direction;
  Loads l = loads_at(p, psi0, F);
  if (!p.compliant) return l;
  // ψ' = ψ0 + Δ(ψ'): a contraction (Δ ~ 1e-3 rad and slowly varying), iterated to round-off.
  for (int k = 0; k < 100; ++k) {
    const bool attached = l.N >= -tension_capacity(p);
    const double psi = psi0 + (attached ? compliance_rotation(p, l.N, l.T, l.M) : 0.0);
    const bool done = std::abs(psi - l.psi) <= 1e-15;
    l = loads_at(p, psi, F);
    if (done) break;
  }
  return l;
}

namespace {
double margin(double demand, double capacity) {
  if (capacity > 0.0) return 1.0 - demand / capacity;
  return demand > 0.0 ? -infinity : 0.0;
}
}  // namespace

Margins margins(const Problem& p, double theta, double F) {
  const Loads l = loads(p, theta, F);
  Margins m;
  m.pull_off_demand = std::max(0.0, -l.N);
  m.pull_off_capacity = tension_capacity(p);
  m.pull_off = p.adhesive ? margin(m.pull_off_demand, m.pull_off_capacity) : (l.N >= 0.0 ? 1.0 : -infinity);
  const bool attached = l.N >= -tension_capacity(p);
  m.sliding_demand = std::abs(l.T);
  m.sliding_capacity = attached ? sliding_capacity(p, l.N) : 0.0;
  m.rolling_demand = std::abs(l.M);
  m.rolling_capacity = attached ? rolling_capacity(p, l.N) : 0.0;
  if (p.sliding) m.sliding = margin(m.sliding_demand, m.sliding_capacity);
  if (p.rolling) m.rolling = margin(m.rolling_demand, m.rolling_capacity);
  m.closest = Limit::pull_off;
  m.closest_margin = m.pull_off;
  if (p.sliding && m.sliding < m.closest_margin) {
    m.closest = Limit::sliding;
    m.closest_margin = m.sliding;
  }
  if (p.rolling && m.rolling < m.closest_margin) {
    m.closest = Limit::rolling;
    m.closest_margin = m.rolling;
  }
  m.holds = m.closest_margin >= 0.0;
  return m;
}

double violation(const Problem& p, const Loads& l, Limit* which) {
  // Each limit is scaled by a fixed force (F_C, or F for Hertz) and by r_1 for torques, so that the value is
  // smooth in F and its sign tells hold (< 0) from failure (> 0).
  const double f_scale = p.adhesive ? p.pc.F_C : std::max(l.F, 1e-300);
  double worst = -infinity;
  Limit arg = Limit::none;
  auto consider = [&](double v, Limit lim) {
    if (v > worst) {
      worst = v;
      arg = lim;
    }
  };
  const double tension = tension_capacity(p);
  consider((-l.N - tension) / f_scale, Limit::pull_off);
  const double N = std::max(l.N, -tension);
  if (p.sliding) consider((std::abs(l.T) - sliding_capacity(p, N)) / f_scale, Limit::sliding);
  if (p.rolling) consider((std::abs(l.M) - rolling_capacity(p, N)) / (f_scale * p.r1), Limit::rolling);
  if (which) *which = arg;
  return worst;
}

double sliding_line_force(double friction, double F_C, double psi) {
  const double d = std::abs(std::sin(psi)) - friction * std::cos(psi);
  return d > 0.0 ? 2.0 * friction * F_C / d : infinity;
}

double rolling_line_force(double F_C, double c, double psi) {
  const double s = std::abs(std::sin(psi)), k = std::cos(psi);
  if (s == 0.0) return infinity;
  return 4.0 * c * F_C * (s + c * k) / (s * s);
}

double pull_off_line_force(double F_C, double psi) {
  const double k = std::cos(psi);
  return k < 0.0 ? F_C / -k : infinity;
}

double hertz_line_force(double E, double R, double r1, double psi) {
  const double t = std::tan(psi);
  return 4.0 * E * r1 * r1 * r1 * t * t * t / (3.0 * R * std::cos(psi));
}

double max_angle(const Problem& p0, Limit which, double F) {
  Problem p = p0;
  p.direction = 0.0;
  p.sliding = which == Limit::sliding;
  p.rolling = which == Limit::rolling;
  // g(θ) = demand - capacity of the chosen limit; increasing in θ on [0, π/2] (demand ∝ sinθ grows, the normal
  // load F·cosθ and with it every capacity shrinks, the lever r_1 - δ/2 grows).
  auto g = [&](double theta) {
    const Loads l = loads(p, theta, F);
    return which == Limit::sliding ? std::abs(l.T) - sliding_capacity(p, l.N)
                                   : std::abs(l.M) - rolling_capacity(p, l.N);
  };
  double lo = 0.0, hi = pi / 2.0;
  if (g(hi) <= 0.0) return hi;
  if (g(lo) > 0.0) return 0.0;
  while (hi - lo > 1e-15) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (g(mid) <= 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace adem::equilibrium
