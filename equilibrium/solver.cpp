#include "equilibrium/solver.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <vector>

#include "dem/common/check.hpp"
#include "dem/contact/jkr.hpp"

namespace adem::equilibrium {

namespace {

// The scaled problem at one angle. n is F_ne/F_C; lengths are in units of r_1.
struct Scaled {
  const Problem* p = nullptr;
  double psi0 = 0.0, cos_psi = 1.0, sin_psi = 0.0;
  bool pressure = false;
  bool compliant = false;  // the angle is the extra unknown w = ψ' (index iw)
  unsigned iw = 0;
  int evaluations = 0;

  double F_C() const { return p->pc.F_C; }
  double r1() const { return p->r1; }

  // x = a/a0 and dx/dn on the load-controlled JKR branch: x = u^(2/3), u = (1 + sqrt(1 + n))/2 = x^(3/2).
  // Near the pull-off point (n → -1) dx/dn diverges; the root is floored so that the gradient stays finite.
  double x(double n) const { return contact::jkr::contact_radius_ratio_from_load(n); }
  double dx_dn(double n) const {
    const double root = std::sqrt(std::max(1.0 + n, 1e-24));
    const double u = 0.5 * (1.0 + root);
    return (2.0 / 3.0) * x(n) / u * (0.25 / root);
  }
  // Lever l/r_1 and its derivative: 1, or 1 - δ/(2r_1) with δ = δ_C·δ-ratio(x).
  double lambda(double n) const { return lever_arm(*p, n * F_C()) / r1(); }
  double dlambda_dn(double n) const {
    if (p->lever == Lever::radius) return 0.0;
    const double xv = x(n);
    const double dratio_dx = contact::cbrt6 * (4.0 * xv - 2.0 / 3.0 / std::sqrt(xv));  // d(δ/δ_C)/dx
    return -0.5 * p->pc.delta_C / r1() * dratio_dx * dx_dn(n);
  }
  // Rolling capacity of the DEM's law, k_r·ξ_crit/(F_C·r_1) = 4x^(3/2)·ξ_crit/r_1, and its derivative.
  double kappa(double n) const { return rolling_capacity(*p, n * F_C()) / (F_C() * r1()); }
  double dkappa_dn(double n) const {
    return 6.0 * std::sqrt(x(n)) * dx_dn(n) * p->pc.xi_crit / r1();
  }
  // Contact radius a/r_1 and its derivative (pressure view).
  double alpha(double n) const { return contact_radius(*p, n * F_C()) / r1(); }
  double dalpha_dn(double n) const { return p->pc.a0 / r1() * dx_dn(n); }
};

enum class Kind { force_normal, force_tangential, torque, pressure_sum, pressure_torque, compliance, slide_pos,
                  slide_neg, roll_pos, roll_neg };

struct Constraint {
  Scaled* s;
  Kind kind;
};

constexpr unsigned iphi = 0, in = 1, it = 2, im = 3, iff = 4, ifr = 5;

// Objective φ (maximised).
double objective(unsigned dim, const double* x, double* grad, void* data) {
  auto* s = static_cast<Scaled*>(data);
  ++s->evaluations;
  if (grad) {
    std::fill(grad, grad + dim, 0.0);
    grad[iphi] = 1.0;
  }
  return x[iphi];
}

double constraint(unsigned dim, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const Constraint*>(data);
  const Scaled& s = *c->s;
  const double mu = s.p->pc.friction;
  const double n = x[in];
  if (grad) std::fill(grad, grad + dim, 0.0);
  switch (c->kind) {
    case Kind::force_normal: {  // n - φ·cosψ   (ψ = w when compliant)
      const double cw = s.compliant ? std::cos(x[s.iw]) : s.cos_psi;
      if (grad) {
        grad[in] = 1.0;
        grad[iphi] = -cw;
        if (s.compliant) grad[s.iw] = x[iphi] * std::sin(x[s.iw]);
      }
      return n - x[iphi] * cw;
    }
    case Kind::force_tangential: {  // t - φ·sinψ
      const double sw = s.compliant ? std::sin(x[s.iw]) : s.sin_psi;
      if (grad) {
        grad[it] = 1.0;
        grad[iphi] = -sw;
        if (s.compliant) grad[s.iw] = -x[iphi] * std::cos(x[s.iw]);
      }
      return x[it] - x[iphi] * sw;
    }
    case Kind::compliance: {  // w - ψ0 - Δ(n, t, m); Δ is linear in t and m, its n-derivative is a central difference
      const Problem& p = *s.p;
      const double Fc = s.F_C(), Mc = Fc * s.r1();
      auto delta = [&](double nn) { return compliance_rotation(p, nn * Fc, x[it] * Fc, x[im] * Mc); };
      const double d0 = delta(n);
      if (grad) {
        const double h = 1e-7 * std::max(1.0, std::abs(n));
        const double dn = n - h > -1.0 ? (delta(n + h) - delta(n - h)) / (2.0 * h) : (delta(n + h) - d0) / h;
        const double unit_t = compliance_rotation(p, n * Fc, Fc, 0.0);  // ∂Δ/∂t
        const double unit_m = compliance_rotation(p, n * Fc, 0.0, Mc);  // ∂Δ/∂m
        grad[s.iw] = 1.0;
        grad[in] = -dn;
        grad[it] = -unit_t;
        grad[im] = -unit_m;
      }
      return x[s.iw] - s.psi0 - d0;
    }
    case Kind::torque: {  // m - t·λ(n)
      const double lam = s.lambda(n);
      if (grad) {
        grad[im] = 1.0;
        grad[it] = -lam;
        grad[in] = -x[it] * s.dlambda_dn(n);
      }
      return x[im] - x[it] * lam;
    }
    case Kind::pressure_sum:  // f_front + f_rear - n
      if (grad) {
        grad[iff] = 1.0;
        grad[ifr] = 1.0;
        grad[in] = -1.0;
      }
      return x[iff] + x[ifr] - n;
    case Kind::pressure_torque: {  // (f_front - f_rear)·α(n) - m
      const double al = s.alpha(n);
      if (grad) {
        grad[iff] = al;
        grad[ifr] = -al;
        grad[in] = (x[iff] - x[ifr]) * s.dalpha_dn(n);
        grad[im] = -1.0;
      }
      return (x[iff] - x[ifr]) * al - x[im];
    }
    case Kind::slide_pos:
    case Kind::slide_neg: {  // ±t - μ(n + 2)
      const double sign = c->kind == Kind::slide_pos ? 1.0 : -1.0;
      if (grad) {
        grad[it] = sign;
        grad[in] = -mu;
      }
      return sign * x[it] - mu * (n + 2.0);
    }
    case Kind::roll_pos:
    case Kind::roll_neg: {  // ±m - κ(n)
      const double sign = c->kind == Kind::roll_pos ? 1.0 : -1.0;
      if (grad) {
        grad[im] = sign;
        grad[in] = -s.dkappa_dn(n);
      }
      return sign * x[im] - s.kappa(n);
    }
  }
  return 0.0;
}

void finish(const Problem& p, double theta, double F, double force_cap, Solution& out) {
  out.force = F;
  out.at_limit = loads(p, theta, F);
  out.unlimited = F >= force_cap * p.pc.F_C * (1.0 - 1e-12);
  if (out.unlimited) {
    out.force = infinity;
    out.binding = Limit::none;
  } else {
    violation(p, out.at_limit, &out.binding);
  }
}

void require_adhesive(const Problem& p) {
  if (!p.adhesive)
    throw InputError("model", "the maximal-load solver needs the jkr model with work of adhesion > 0 (without "
                              "adhesion the Hertz line is a minimal load)");
}

}  // namespace

Solution max_force_bracket(const Problem& p, double theta, double force_cap) {
  require_adhesive(p);
  check::in_range("theta", theta, 0.0, contact::pi / 2.0);
  Solution out;
  out.method = "bracket";
  const double F_C = p.pc.F_C;
  auto v = [&](double phi) { return violation(p, loads(p, theta, phi * F_C)); };
  // March up from a load far below any line until the first violated limit, then bisect.
  double lo = 0.0, hi = 1e-9;
  while (hi < force_cap && v(hi) <= 0.0) {
    lo = hi;
    hi *= 1.1;
  }
  if (hi >= force_cap) {
    if (v(force_cap) <= 0.0) {
      finish(p, theta, force_cap * F_C, force_cap, out);
      return out;
    }
    hi = force_cap;
  }
  while (hi - lo > 1e-15 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (v(mid) <= 0.0 ? lo : hi) = mid;
  }
  finish(p, theta, lo * F_C, force_cap, out);
  return out;
}

namespace {

// One SLSQP run from the point of the balance at φ0 (F = φ0·F_C); returns the raw φ and fills the diagnostics.
double run_slsqp(const Problem& p, Scaled& s, double phi0, const SolverOptions& o, Solution& out) {
  const unsigned dim = (s.pressure ? 6u : 4u) + (s.compliant ? 1u : 0u);
  s.iw = dim - 1;
  nlopt::opt opt(nlopt::LD_SLSQP, dim);
  opt.set_max_objective(objective, &s);
  std::vector<Constraint> eq{{&s, Kind::force_normal}, {&s, Kind::force_tangential}, {&s, Kind::torque}};
  if (s.pressure) {
    eq.push_back({&s, Kind::pressure_sum});
    eq.push_back({&s, Kind::pressure_torque});
  }
  if (s.compliant) eq.push_back({&s, Kind::compliance});
  std::vector<Constraint> ineq;
  if (p.sliding) {
    ineq.push_back({&s, Kind::slide_pos});
    ineq.push_back({&s, Kind::slide_neg});
  }
  if (p.rolling && !s.pressure) {
    ineq.push_back({&s, Kind::roll_pos});
    ineq.push_back({&s, Kind::roll_neg});
  }
  for (Constraint& c : eq) opt.add_equality_constraint(constraint, &c, 1e-13);
  for (Constraint& c : ineq) opt.add_inequality_constraint(constraint, &c, 1e-13);
  const double cap = o.force_cap, big = 1e6 * o.force_cap;
  std::vector<double> lb{0.0, -1.0, -cap, -cap}, ub{cap, cap, cap, cap};
  if (s.pressure) {  // f_front, f_rear ≥ -1: the rim holds down to -F_C (the pull-off force)
    lb.insert(lb.end(), {-1.0, -1.0});
    ub.insert(ub.end(), {big, big});
  }
  if (s.compliant) {  // ψ' within a radian of ψ0 (Δ is ~1e-3)
    lb.push_back(s.psi0 - 1.0);
    ub.push_back(s.psi0 + 1.0);
  }
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_xtol_rel(o.xtol_rel);
  opt.set_maxeval(o.max_evaluations);

  // Start on the balance (the equalities hold; the limits may not).
  std::vector<double> x(dim, 0.0);
  const Loads l0 = loads(p, s.psi0 - p.direction, phi0 * s.F_C());  // compliant: the self-consistent ψ'
  x[iphi] = phi0;
  x[in] = std::max(-1.0, l0.N / s.F_C());
  x[it] = l0.T / s.F_C();
  x[im] = x[it] * s.lambda(x[in]);
  if (s.compliant) x[s.iw] = l0.psi;
  if (s.pressure) {
    const double d = x[im] / s.alpha(x[in]);  // f_front - f_rear
    x[ifr] = std::max(-1.0, 0.5 * (x[in] - d));  // inside the bounds (NLopt rejects a start outside them)
    x[iff] = x[in] - x[ifr];
  }
  double best = 0.0;
  // SLSQP often ends with "roundoff limited" at the optimum (it cannot improve further in floating point); the
  // point it leaves in x is kept and judged by the checks like any other.
  try {
    out.nlopt_status = static_cast<int>(opt.optimize(x, best));
  } catch (const nlopt::roundoff_limited&) {
    out.nlopt_status = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
  } catch (const std::exception&) {
    out.nlopt_status = -100;
  }
  double res = 0.0;
  for (Constraint& c : eq) res = std::max(res, std::abs(constraint(dim, x.data(), nullptr, &c)));
  out.residual = res;
  return x[iphi];
}

}  // namespace

Solution max_force(const Problem& p, double theta, const SolverOptions& o) {
  require_adhesive(p);
  check::in_range("theta", theta, 0.0, contact::pi / 2.0);
  Scaled s;
  s.p = &p;
  const double psi = theta + p.direction;
  s.psi0 = psi;
  s.cos_psi = std::cos(psi);
  s.sin_psi = std::sin(psi);
  s.pressure = p.rolling && p.rolling_model == RollingModel::pressure;
  s.compliant = p.compliant;
  const double cap = o.force_cap, F_C = p.pc.F_C;
  auto v = [&](double phi) { return violation(p, loads(p, theta, phi * F_C)); };

  // Checks on an answer φ: the balance holds, φ is on the boundary of the limits (or at the cap inside them), and
  // the loads below it hold (sampled at 64 geometric steps down to 1e-6·φ), so that φ is the first limit met by
  // a growing load and not the far end of a second admissible interval (the pressure view can re-enter
  // equilibrium at high load).
  auto acceptable = [&](double phi, const Solution& r) {
    const bool status_ok = r.nlopt_status > 0 || r.nlopt_status == static_cast<int>(nlopt::ROUNDOFF_LIMITED);
    if (!status_ok || !std::isfinite(phi) || phi <= 0.0) return false;
    if (r.residual > 1e-9 * std::max(1.0, phi)) return false;
    const bool at_cap = phi >= cap * (1.0 - 1e-12);
    const double viol = v(phi);
    if (at_cap ? viol > 0.0 : std::abs(viol) > 1e-8) return false;
    for (int k = 1; k <= 64; ++k)
      if (v(phi * std::pow(1e-6, k / 64.0)) > 1e-12) return false;
    return true;
  };

  // Starts: the unloaded scale F_C, then around it, then the cap itself (which settles unlimited cases, where a
  // linear objective without a binding constraint gives SLSQP's quasi-Newton model nothing to stop on).
  Solution out;
  out.method = "nlopt-slsqp";
  int evaluations = 0;
  for (double phi0 : {1.0, 0.1, 10.0, cap}) {
    Solution trial;
    s.evaluations = 0;
    const double phi = std::clamp(run_slsqp(p, s, phi0, o, trial), 0.0, cap);
    evaluations += s.evaluations;
    trial.nlopt_force = phi * F_C;
    trial.boundary_violation = v(phi);
    out.nlopt_status = trial.nlopt_status;
    out.residual = trial.residual;
    out.nlopt_force = trial.nlopt_force;
    out.boundary_violation = trial.boundary_violation;
    if (acceptable(phi, trial)) {
      out.evaluations = evaluations;
      finish(p, theta, trial.nlopt_force, cap, out);
      return out;
    }
  }
  out.evaluations = evaluations;
  if (!o.fallback) {
    finish(p, theta, out.nlopt_force, cap, out);
    return out;
  }
  Solution b = max_force_bracket(p, theta, cap);
  b.nlopt_force = out.nlopt_force;
  b.nlopt_status = out.nlopt_status;
  b.evaluations = out.evaluations;
  b.residual = out.residual;
  b.boundary_violation = out.boundary_violation;
  b.fallback_used = true;
  return b;
}

PointAssessment assess_point(const Problem& p, double theta, double force) {
  PointAssessment a;
  a.loads = loads(p, theta, force);
  a.margins = margins(p, theta, force);
  if (!p.adhesive) return a;
  const Solution sol = max_force(p, theta);
  a.max_force = sol.force;
  a.binding = sol.binding;
  for (auto lim : {Limit::sliding, Limit::rolling}) {
    Problem q = p;
    q.sliding = lim == Limit::sliding;
    q.rolling = lim == Limit::rolling;
    (lim == Limit::sliding ? a.max_force_sliding : a.max_force_rolling) = max_force(q, theta).force;
  }
  return a;
}

}  // namespace adem::equilibrium
